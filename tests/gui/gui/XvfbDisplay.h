#pragma once
// A display for the window tests: the one in $DISPLAY when there is one (a desktop, or
// `xvfb-run`), else a private Xvfb server started for the test process and stopped at its
// end. Xvfb chooses a free display number itself and reports it through -displayfd.

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace keelson::gui::test {

class XvfbDisplay {
public:
    XvfbDisplay()
    {
        if (const char* display = std::getenv("DISPLAY"); display != nullptr && *display != '\0') return;
        int fds[2];
        if (pipe(fds) != 0) throw std::runtime_error("XvfbDisplay: pipe failed");
        pid_ = fork();
        if (pid_ < 0) throw std::runtime_error("XvfbDisplay: fork failed");
        if (pid_ == 0) {
            close(fds[0]);
            // The server dies with the test, however the test ends, and keeps quiet: it must
            // not hold the test's output open either.
            prctl(PR_SET_PDEATHSIG, SIGTERM);
            const int null = open("/dev/null", O_RDWR);
            dup2(null, STDIN_FILENO);
            dup2(null, STDOUT_FILENO);
            dup2(null, STDERR_FILENO);
            const std::string fd = std::to_string(fds[1]);
            execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1600x1000x24", "-nolisten",
                   "tcp", "-noreset", static_cast<char*>(nullptr));
            _exit(127);
        }
        close(fds[1]);
        std::string number;
        char c = 0;
        while (read(fds[0], &c, 1) == 1 && c != '\n') number += c;
        close(fds[0]);
        if (number.empty()) {
            stop();
            throw std::runtime_error("XvfbDisplay: Xvfb did not start (is the xvfb package installed?)");
        }
        setenv("DISPLAY", (":" + number).c_str(), 1);
    }
    ~XvfbDisplay() { stop(); }
    XvfbDisplay(const XvfbDisplay&) = delete;
    XvfbDisplay& operator=(const XvfbDisplay&) = delete;

    bool started() const { return pid_ > 0; }

private:
    void stop()
    {
        if (pid_ <= 0) return;
        kill(pid_, SIGTERM);
        waitpid(pid_, nullptr, 0);
        pid_ = -1;
    }

    pid_t pid_ = -1;
};

}  // namespace keelson::gui::test
