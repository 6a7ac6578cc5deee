#pragma once
// A published field: a typed view onto a model's own variable, plus its metadata and its forcing.
//
// Forcing follows thesis Fig 5.9. A forced output keeps the model's actual value in memory (the
// model may go on computing it) but every reader and every link downstream sees the forced value.
// A forced input or parameter is written into the model's memory, and written again before each
// of the owner's entry points, so a link or the model itself cannot move it; unforcing gives
// back the value it had before the force.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "kernel/field_type.h"
#include "kernel/literal.h"
#include "kernel/persist.h"
#include "kernel/result.h"

namespace leme {

class Field;

// Told when a field's forcing changes, so the owner keeps a short list of what to re-apply.
class ForcingListener {
  public:
    virtual ~ForcingListener() = default;
    virtual void forcingChanged(Field& field) = 0;
};

class Field {
  public:
    Field(std::string name, std::string path, FieldType type, std::size_t count, void* data,
          FieldMeta meta, ForcingListener* listener);

    const std::string& name() const { return name_; }
    const std::string& path() const { return path_; }  // "Instance.Field" or "Parent/Child.Field"
    FieldType type() const { return type_; }
    ElementKind elementKind() const { return elementKind_; }
    std::size_t count() const { return count_; }
    std::size_t byteSize() const { return count_ * elementSize_; }
    const FieldMeta& meta() const { return meta_; }
    bool isScalar() const { return count_ == 1; }

    // Steering. `element` addresses one element of a vector, quaternion or array.
    // A refused command changes nothing and says why, naming the field and the rule.
    Result set(const Literal& value, std::optional<std::size_t> element = std::nullopt);
    Result force(const Literal& value, std::optional<std::size_t> element = std::nullopt);
    Result unforce(std::optional<std::size_t> element = std::nullopt);
    // Checks a value as set/force would, without applying it.
    Result check(const Literal& value, std::optional<std::size_t> element = std::nullopt) const;
    // The same in two halves, so a command is converted once: `convert` turns the text into
    // the field's bytes (one element, or all of them), `setBytes`/`forceBytes` apply them.
    Result convert(const Literal& value, std::optional<std::size_t> element,
                   std::vector<std::byte>& bytes) const;
    Result setBytes(const std::vector<std::byte>& bytes, std::optional<std::size_t> element);
    Result forceBytes(const std::vector<std::byte>& bytes, std::optional<std::size_t> element);

    bool anyForced() const { return anyForced_; }
    bool isForced(std::size_t element) const { return forcedMask_[element] != 0; }

    // The value readers see: the forced value where forced, else the model's memory.
    const std::byte* effectiveElement(std::size_t element) const;
    // The whole value readers see, composed in a buffer of the field's when anything is forced.
    const std::byte* effectiveData() const;
    const std::byte* actualElement(std::size_t element) const {
        return data_ + element * elementSize_;
    }
    double elementAsDouble(std::size_t element) const;
    std::string elementText(std::size_t element) const;
    std::string valueText() const;  // scalar text, or "[a,b,c]"

    // Writes forced values over the model's memory (inputs and parameters; see the file comment).
    void overwriteWithForced();
    // Snapshots: memory, forcing and the pre-force values, exactly.
    void storeState(StateWriter& writer) const;
    void restoreState(StateReader& reader);
    // Raw access for links and snapshots.
    std::byte* data() { return data_; }
    const std::byte* data() const { return data_; }

  private:
    Result convertItem(const std::string& item, std::size_t element, std::byte* out) const;
    void notifyForcing();
    Result refusedNow() const;  // meta().refusal's answer, naming the field

    std::string name_;
    std::string path_;
    FieldType type_;
    ElementKind elementKind_;
    std::size_t count_;
    std::size_t elementSize_;
    std::byte* data_;
    FieldMeta meta_;
    ForcingListener* listener_;
    bool anyForced_ = false;
    std::vector<unsigned char> forcedMask_;
    std::vector<std::byte> forcedBytes_;
    std::vector<std::byte> savedBytes_;  // inputs/parameters: the value before forcing
    mutable std::vector<std::byte> effectiveBytes_;  // effectiveData()'s composition
};

// Splits "Inst.Field[2]" into the field path and the element index.
struct FieldAddress {
    std::string path;
    std::optional<std::size_t> element;
};
std::optional<FieldAddress> parseFieldAddress(const std::string& text);

}  // namespace leme
