#pragma once
// What a model uses in Publish to expose its variables as fields and its operations as entry
// points. The kernel keeps a typed view onto the model's own memory; the model reads and writes
// its variables directly, with no lookup on the hot path.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "kernel/field_string.h"
#include "kernel/field_type.h"

namespace leme {

class Model;

class Publisher {
  public:
    explicit Publisher(Model& model) : model_(model) {}

    void field(const std::string& name, bool& value, FieldMeta meta);
    void field(const std::string& name, std::int32_t& value, FieldMeta meta);
    void field(const std::string& name, std::int64_t& value, FieldMeta meta);
    void field(const std::string& name, double& value, FieldMeta meta);
    void field(const std::string& name, Eigen::Vector3d& value, FieldMeta meta);
    // Stored x, y, z, w, as Eigen keeps its coefficients.
    void field(const std::string& name, Eigen::Quaterniond& value, FieldMeta meta);
    void array(const std::string& name, std::span<double> values, FieldMeta meta);
    // meta.enumNames names the values 0..n-1.
    void enumeration(const std::string& name, std::int32_t& value, FieldMeta meta);
    // A string of up to FieldString::kMaxLength characters (device names, file paths).
    void field(const std::string& name, FieldString& value, FieldMeta meta);

    void entryPoint(const std::string& name, std::function<void()> body, std::string description);
    // An entry point in parts that threads may share (EntryPoint::parts): `prepare` runs first,
    // then part(i) for i < parts() in any order or at once, then `finish` in order.
    void entryPoint(const std::string& name, std::function<void()> prepare,
                    std::function<std::size_t()> parts, std::function<void(std::size_t)> part,
                    std::function<void()> finish, std::string description);
    // Declares that these entry points of the model touch disjoint memory, so the scheduler may
    // run them at the same time on different threads. Unless declared, two entry points of one
    // model never run at once.
    void independent(const std::vector<std::string>& entryPoints);

    // Declares that `output` is computed from `sources` (inputs, parameters, other outputs; a
    // child's as "Child.Field"). The model reads an output source through effective(), so a
    // forced source moves the output. Checked when the scenario is built.
    void dependsOn(const std::string& output, std::vector<std::string> sources);

  private:
    void add(const std::string& name, FieldType type, std::size_t count, void* data,
             FieldMeta meta);
    Model& model_;
};

}  // namespace leme
