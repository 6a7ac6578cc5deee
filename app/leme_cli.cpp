// leme-cli: the headless runner (validate, fields, run) and the session tools (tree, branch,
// export). Exit 0 on success, 2 on any error, with a message on stderr.

#include <iostream>

#include "app/cli_commands.h"
#include "kernel/model_registry.h"
#include "models/register_models.h"
#ifdef LEME_WITH_REMOTE
#include "remote/serve_command.h"
#endif

int main(int argc, char** argv) {
    using namespace leme;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && args[0] == "serve") {  // its own options (remote/serve_command.h)
#ifdef LEME_WITH_REMOTE
        return remote::commandServe(args);
#else
        return cli::fail("serve: this leme-cli was built without Qt (LEME_BUILD_GUI=OFF)");
#endif
    }
    cli::Options options;
    std::string error;
    if (!cli::parseOptions(args, options, error)) {
        std::cerr << "leme-cli: " << error << "\n" << cli::usage();
        return cli::kExitError;
    }
    if (options.command == "help") {
        std::cout << cli::usage();
        return 0;
    }
    ModelRegistry registry;
    models::registerAllModels(registry);
    try {
        if (options.command == "validate") return cli::commandValidate(options, registry);
        if (options.command == "fields") return cli::commandFields(options, registry);
        if (options.command == "deps") return cli::commandDeps(options, registry);
        if (options.command == "describe") return cli::commandDescribe(options, registry);
        if (options.command == "run") return cli::commandRun(options, registry);
        if (options.command == "tree") return cli::commandTree(options);
        if (options.command == "models") return cli::commandModels(registry);
        if (options.command == "branch") return cli::commandBranch(options, registry);
        return cli::commandExport(options, registry);
    } catch (const std::exception& e) {
        return cli::fail(e.what());
    }
}
