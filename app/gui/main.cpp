// keelson: the desktop workbench. `keelson [CASE.json]` opens the case, or a new case from
// the dam-break example when none is given.
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>

#include "app/ProcessMemory.h"
#include "gui/MainWindow.h"

int main(int argc, char** argv)
{
    keelson::app::keepFreedMemoryForReuse();
    // VTK's widget needs its OpenGL format before the application exists (DESIGN.md).
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("keelson"));
    QApplication::setOrganizationName(QStringLiteral("Keelson"));
    QApplication::setApplicationVersion(QStringLiteral(KEELSON_VERSION));
    QApplication::setWindowIcon(QIcon(qEnvironmentVariable("KEELSON_RESOURCE_DIR", QStringLiteral(KEELSON_RESOURCE_DIR)) +
                                      QStringLiteral("/icons/keelson.svg")));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Keelson, a workbench for ship hydrodynamics"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("case"), QStringLiteral("A Keelson case file (.json) to open"));
    parser.process(app);

    keelson::gui::MainWindow window;
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty() || !window.openCase(files.front(), false)) window.newCase(false);
    window.show();
    return QApplication::exec();
}
