#include "app/batch/FigureProcess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <vector>

extern char** environ;

namespace keelson::batch {

namespace fs = std::filesystem;

namespace {

// keelson-figures' exit status for a specification the results cannot satisfy
// (app/figures/main.cpp).
constexpr int kChildInvalid = 1;

// Everything the child writes to stdout and stderr, in order, until it closes them.
std::string readAll(int fd)
{
    std::string text;
    char buffer[4096];
    for (;;) {
        const ssize_t n = read(fd, buffer, sizeof buffer);
        if (n > 0) text.append(buffer, static_cast<std::size_t>(n));
        else if (n == 0 || errno != EINTR) break;
    }
    return text;
}

// The child's line "figure: PATH" is its answer; the other lines are its diagnostics. A
// failed child's lines, without its "keelson-figures: " prefix, are the reason.
struct ChildOutput {
    std::string figure;
    std::string other;
};

ChildOutput splitOutput(const std::string& text)
{
    static const std::string answer = "figure: ", prefix = "keelson-figures: ";
    ChildOutput out;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        start = end + 1;
        if (line.rfind(answer, 0) == 0) {
            out.figure = line.substr(answer.size());
            continue;
        }
        if (line.rfind(prefix, 0) == 0) line.erase(0, prefix.size());
        if (!out.other.empty()) out.other += '\n';
        out.other += line;
    }
    return out;
}

}  // namespace

fs::path figureProgram()
{
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    if (error) {
        throw std::runtime_error("cannot locate keelson-figures: /proc/self/exe: " +
                                 error.message());
    }
    return self.parent_path() / "keelson-figures";
}

fs::path drawFigure(const fs::path& resultsDir, const std::string& spec,
                    const FigureTarget& target)
{
    const fs::path program = figureProgram();
    if (access(program.c_str(), X_OK) != 0) {
        throw std::runtime_error("figures are drawn by " + program.string() + ", which " +
                                 (errno == ENOENT ? "does not exist" : std::strerror(errno)) +
                                 "; build the keelson-figures target, or install it next to "
                                 "keelson-batch");
    }
    int pipeFds[2];
    if (pipe2(pipeFds, O_CLOEXEC) != 0) {
        throw std::runtime_error(std::string("cannot start keelson-figures: pipe: ") +
                                 std::strerror(errno));
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDERR_FILENO);
    const std::string results = resultsDir.string(), output = target.path.string();
    const char* mode = target.isFolder ? "--folder" : "--png";
    std::vector<char*> argv{const_cast<char*>(program.c_str()), const_cast<char*>(results.c_str()),
                            const_cast<char*>(spec.c_str()), const_cast<char*>(mode),
                            const_cast<char*>(output.c_str()), nullptr};
    // Buffered output of ours must not appear after the child's.
    std::fflush(stdout);
    std::fflush(stderr);
    pid_t child = 0;
    const int spawned = posix_spawn(&child, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(pipeFds[1]);
    if (spawned != 0) {
        close(pipeFds[0]);
        throw std::runtime_error("cannot start " + program.string() + ": " +
                                 std::strerror(spawned));
    }
    const ChildOutput out = splitOutput(readAll(pipeFds[0]));
    close(pipeFds[0]);
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !out.figure.empty()) {
        if (!out.other.empty()) std::fprintf(stderr, "%s\n", out.other.c_str());
        return out.figure;
    }
    const std::string reason = !out.other.empty() ? out.other : "no reason given";
    if (WIFEXITED(status) && WEXITSTATUS(status) == kChildInvalid) {
        throw std::invalid_argument(reason);
    }
    if (WIFSIGNALED(status)) {
        throw std::runtime_error(program.string() + " was killed by signal " +
                                 std::to_string(WTERMSIG(status)) + " (" +
                                 strsignal(WTERMSIG(status)) + ") drawing " + spec + ": " + reason);
    }
    throw std::runtime_error(reason);
}

}  // namespace keelson::batch
