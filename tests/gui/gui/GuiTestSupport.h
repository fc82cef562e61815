#pragma once
// Shared by the gui tests: one QApplication per test process (the "offscreen" platform
// unless a display is given, so logic tests run anywhere), the example case, and a
// temporary folder removed at the end of the test.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <functional>

#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QThread>

#include <nlohmann/json.hpp>

#include "gui/document/CaseDocument.h"
#include "io/case/CaseFile.h"

#if defined(__SANITIZE_ADDRESS__)
// For the asan preset: fontconfig (under Qt's font database) and libdbus (under Qt's
// platform integration) keep allocations for the life of the process; that is the
// libraries' business, not a leak of ours.
extern "C" const char* __lsan_default_suppressions()
{
    return "leak:libfontconfig.so\nleak:libdbus-1.so\n";
}
#endif

namespace keelson::gui::test {

// Processes events until `done` holds or `milliseconds` pass; returns `done()`.
inline bool waitFor(const std::function<bool()>& done, int milliseconds = 20000)
{
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < milliseconds) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(1);
    }
    return done();
}

inline QApplication& application()
{
    static int argc = 1;
    static char name[] = "keelson-gui-test";
    static char* argv[] = {name, nullptr};
    static QApplication* app = [] {
        if (std::getenv("DISPLAY") == nullptr && std::getenv("QT_QPA_PLATFORM") == nullptr) {
            setenv("QT_QPA_PLATFORM", "offscreen", 1);
        }
        return new QApplication(argc, argv);
    }();
    return *app;
}

// The damBreak example as the editor holds it (as written, no defaults filled in).
inline nlohmann::json exampleCase()
{
    std::ifstream in(CaseDocument::templateCasePath().toStdString());
    return nlohmann::json::parse(in);
}

class TemporaryFolder {
public:
    TemporaryFolder()
    {
        std::random_device device;
        path_ = std::filesystem::temp_directory_path() /
                ("keelson-gui-test-" + std::to_string(device()));
        std::filesystem::create_directories(path_);
    }
    ~TemporaryFolder()
    {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

}  // namespace keelson::gui::test
