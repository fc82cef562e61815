#pragma once
// The subcommands of keelson-batch. Each returns the process exit status (main.cpp's
// --help text documents them).

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace keelson::batch {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

int runCommand(const std::vector<std::string>& args, const std::atomic<bool>& stop);
int renderCommand(const std::vector<std::string>& args);
int checkCommand(const std::vector<std::string>& args);

}  // namespace keelson::batch
