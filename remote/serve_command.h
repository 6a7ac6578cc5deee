#pragma once
// leme-cli serve SCENARIO [--listen ADDR:PORT] [--token-file FILE] [--read-only]
//                         [--viewer-token-file FILE]
//                         [--cert FILE --key FILE] [--mode afap|realtime|accelerated:F] [--run]
//                         [--until SECONDS] [--journal FILE] [--write-journal FILE]
// The scenario headless, steered by remote clients (docs/remote.md). Runs until SIGINT or
// SIGTERM; --write-journal then writes what was applied, each remote command with its sender.

#include <string>
#include <vector>

namespace leme::remote {

int commandServe(const std::vector<std::string>& args);
std::string serveUsage();

}  // namespace leme::remote
