// leme-cli deps and describe: what a field affects, and everything about one field.

#include <cmath>
#include <iostream>

#include "app/cli_commands.h"
#include "kernel/model_registry.h"
#include "kernel/simulator.h"

namespace leme::cli {

namespace {

const Field* findOrFail(const Simulator& sim, const std::string& path) {
    const Field* f = sim.findField(path);
    if (!f) {
        fail("unknown field " + path + " (leme-cli fields SCENARIO lists them)");
    }
    return f;
}

}  // namespace

int commandDeps(const Options& options, const ModelRegistry& registry) {
    auto sim = loadForCli(options.scenario, options.epoch, registry);
    if (!sim) return kExitError;
    const Field* field = findOrFail(*sim, options.fieldPath);
    if (!field) return kExitError;
    for (const Field* f : sim->affectedBy(*field)) std::cout << f->path() << '\n';
    return 0;
}

int commandDescribe(const Options& options, const ModelRegistry& registry) {
    auto sim = loadForCli(options.scenario, options.epoch, registry);
    if (!sim) return kExitError;
    const Field* f = findOrFail(*sim, options.fieldPath);
    if (!f) return kExitError;
    const FieldMeta& meta = f->meta();
    std::cout << "path         " << f->path() << '\n'
              << "type         " << fieldTypeName(f->type(), f->count()) << '\n'
              << "unit         " << (meta.unit.empty() ? "-" : meta.unit) << '\n'
              << "kind         " << fieldKindName(meta.kind) << '\n'
              << "state        " << (meta.state ? "yes (snapshots and sessions keep it)" : "no")
              << '\n'
              << "description  " << meta.description << '\n';
    if (std::isfinite(meta.min) || std::isfinite(meta.max)) {
        std::cout << "range        [" << formatDouble(meta.min) << ", " << formatDouble(meta.max)
                  << "]\n";
    }
    if (!meta.enumNames.empty()) {
        std::cout << "values      ";
        for (std::size_t i = 0; i < meta.enumNames.size(); ++i) {
            std::cout << ' ' << meta.enumNames[i] << '=' << i;
        }
        std::cout << '\n';
    }
    std::cout << "initial      " << f->valueText() << '\n';
    for (const FieldLink& l : sim->links()) {
        if (l.destination == f) std::cout << "link in      " << l.text() << '\n';
    }
    for (const FieldLink& l : sim->links()) {
        if (l.source == f) std::cout << "link out     " << l.text() << '\n';
    }
    for (const Field* s : sim->directSources(*f)) {
        std::cout << "depends on   " << s->path() << '\n';
    }
    for (const Field* d : sim->directDependents(*f)) {
        std::cout << "affects      " << d->path() << '\n';
    }
    return 0;
}

}  // namespace leme::cli
