#include "app/batch/BatchCommands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/batch/CommandOptions.h"
#include "app/batch/FigureProcess.h"
#include "io/case/CaseFile.h"
#include "io/results/CaseFigureSpec.h"
#include "io/results/ResultsLayout.h"
#include "io/setup/CaseRun.h"
#include "solver/core/ThreadBalance.h"

namespace keelson::batch {

namespace {

namespace fs = std::filesystem;

constexpr int kExitSetup = 12;
constexpr int kExitDiverged = 13;
constexpr int kExitFigure = 14;
constexpr int kExitInterrupted = 130;

class Progress {
public:
    void update(const StepReport& r, bool force = false)
    {
        const auto now = std::chrono::steady_clock::now();
        if (!force && now - last_ < std::chrono::seconds(1)) return;
        last_ = now;
        const double fraction = r.endTime > 0 ? r.time / r.endTime : 0;
        const double left = fraction > 0 ? r.wallSeconds * (1 - fraction) / fraction : 0;
        std::fprintf(stderr,
                     "  t = %.4g / %.4g s (%5.1f %%)  step %ld  dt = %.3g s  Co = %.3f  "
                     "wall %.1f s, about %.0f s left\n",
                     r.time, r.endTime, 100 * fraction, r.step, r.deltaT, r.courant,
                     r.wallSeconds, left);
    }

private:
    std::chrono::steady_clock::time_point last_{};
};

}  // namespace

int runCommand(const std::vector<std::string>& args, const std::atomic<bool>& stop)
{
    fs::path caseFile, resultsDir;
    bool figures = false;
    int threads = 0;
    double endTime = -1;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--figures") figures = true;
        else if (args[i] == "--threads") threads = parseCount("--threads", takeValue(args, i));
        else if (args[i] == "--results") resultsDir = takeValue(args, i);
        else if (args[i] == "--end-time") {
            endTime = parseNumber("--end-time", takeValue(args, i));
            if (!(endTime > 0)) throw UsageError("--end-time needs a time above 0 s");
        }
        else if (!args[i].empty() && args[i][0] == '-') throw UsageError("unknown option " + args[i]);
        else if (caseFile.empty()) caseFile = args[i];
        else throw UsageError("more than one case file given");
    }
    if (caseFile.empty()) throw UsageError("no case file given");

    nlohmann::json doc;
    try {
        doc = loadCase(caseFile);
    } catch (const CaseError& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return e.exitCode();
    }
    if (endTime > 0) doc["solver"]["endTime"] = endTime;

    std::ofstream logStream;
    auto logLine = [&](const std::string& line) {
        std::fprintf(stderr, "%s\n", line.c_str());
        if (logStream) logStream << line << '\n' << std::flush;
    };
    std::unique_ptr<CaseRun> run;
    try {
        CaseRunOptions options;
        options.resultsDirectory = resultsDir;
        options.threads = threads;
        options.log = logLine;
        std::fprintf(stderr, "keelson-batch: setting up %s\n", caseFile.string().c_str());
        run = std::make_unique<CaseRun>(doc, caseFile, options);
        logStream.open(run->logFile());
    } catch (const CaseSetupError& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return kExitSetup;
    } catch (const CaseError& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return e.exitCode();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "keelson-batch: %s: cannot be set up: %s\n",
                     caseFile.string().c_str(), e.what());
        return kExitSetup;
    }
    logLine("case " + run->name() + ": " + std::to_string(run->mesh().nCells()) + " cells, end time " +
            std::to_string(run->simulation().controls().endTime) + " s, results in " +
            run->resultsDirectory().string());

    // Figures declared in the case: 3D views as the run reaches their times, plots at the
    // end and, with "every", also during the run (each time over the same file).
    const nlohmann::json caseFigures = doc.value("figures", nlohmann::json::array());
    if (figures) {
        // A comparison's reference data is read only when the figure is drawn, at the end:
        // a missing file is reported now, before the run.
        for (std::size_t i = 0; i < caseFigures.size(); ++i) {
            if (caseFigures[i].value("kind", "") != "comparison") continue;
            const fs::path reference = results::comparisonReferenceFile(caseFigures[i], caseFile);
            if (!fs::is_regular_file(reference)) {
                std::fprintf(stderr,
                             "keelson-batch: %s: /figures/%zu/reference/file: no such file %s\n",
                             caseFile.filename().string().c_str(), i, reference.string().c_str());
                return kExitSetup;
            }
        }
    }
    int figureFailures = 0;
    std::vector<fs::path> figureFiles;
    auto drawFigure = [&](const nlohmann::json& figure, double time) {
        const std::string name = figure.value("name", "figure");
        const bool fieldView = results::isFieldView(figure);
        const fs::path out =
            results::figuresDirectory(run->resultsDirectory()) /
            (fieldView ? name + "_t" + std::to_string(time).substr(0, 6) + ".png" : name + ".png");
        try {
            fs::create_directories(out.parent_path());
            const std::string spec =
                results::caseFigureSpecText(figure, time, run->monitorsFile(), caseFile);
            const fs::path drawn =
                batch::drawFigure(run->resultsDirectory(), spec, FigureTarget::file(out));
            if (std::find(figureFiles.begin(), figureFiles.end(), drawn) == figureFiles.end()) {
                figureFiles.push_back(drawn);
            }
        } catch (const std::exception& e) {
            ++figureFailures;
            logLine("figure '" + name + "' failed: " + e.what());
        }
    };
    if (figures) {
        for (const auto& figure : caseFigures) {
            const double every = figure.value("every", 0.0);
            if (every <= 0) continue;
            run->simulation().addCallback("figure", Schedule::everySeconds(every),
                                          [&, figure](const Simulation& s, const StepReport&) {
                                              drawFigure(figure, s.time());
                                          });
        }
    }

    Progress progress;
    run->simulation().addCallback("progress", Schedule::everyStep(),
                                  [&](const Simulation&, const StepReport& r) { progress.update(r); });
    const auto started = std::chrono::steady_clock::now();
    const long long regionsBefore = ThreadBalance::ofThisThread().regions();
    const double regionSecondsBefore = ThreadBalance::ofThisThread().regionSeconds();
    bool completed = false;
    try {
        completed = run->simulation().run(&stop);
    } catch (const SimulationDiverged& e) {
        logLine(std::string("keelson-batch: ") + e.what());
        logLine("the last good state is the last one written, in " + run->fieldsCollection().string());
        return kExitDiverged;
    }
    progress.update(run->simulation().lastReport(), true);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!completed) {
        run->writeFields();
        logLine("stopped at t = " + std::to_string(run->simulation().time()) +
                " s; that state is written");
    }
    if (figures) {
        for (const auto& figure : caseFigures) {
            if (!results::isFieldView(figure)) drawFigure(figure, run->simulation().time());
        }
    }
    std::ostringstream done;
    done << (completed ? "finished" : "stopped") << ": " << run->simulation().stepCount()
         << " steps in " << wall << " s wall time";
    // How the loops ended up shared among the threads (solver/core/ThreadBalance.h): far
    // from equal overall parts, one CPU ran slower than the others; the idle seconds are
    // what the parts of each loop site still left uneven.
    const ThreadBalance& balance = ThreadBalance::ofThisThread();
    if (balance.threads() > 1) {
        done << " on " << balance.threads() << " threads (overall parts";
        for (int t = 0; t < balance.threads(); ++t) {
            done << (t == 0 ? " " : " / ") << std::lround(100 * balance.share(t)) << " %";
        }
        char idle[96];
        std::snprintf(idle, sizeof idle, "; idle at the loops' ends %.2f s of %.2f s busy",
                      balance.idleSecondsAtSites(), balance.busySecondsAtSites());
        done << idle << ")";
    }
    // The stepping's parallel regions (solver/core/ParallelLoops.h): the rest of its wall
    // time is the main thread's work alone and the writing of the fields.
    char regions[128];
    std::snprintf(regions, sizeof regions, "; %lld parallel regions, %.2f s in them",
                  balance.regions() - regionsBefore,
                  balance.regionSeconds() - regionSecondsBefore);
    done << regions;
    logLine(done.str());
    // For finding the loops that scale badly (tests/benchmarks/README.md): each loop
    // site's busy and idle seconds, written where KEELSON_LOOP_SITE_TIMES says.
    if (const char* sitesFile = std::getenv("KEELSON_LOOP_SITE_TIMES")) {
        std::ofstream out(sitesFile);
        out << "busy [s],idle [s],share of thread 0 [-],site\n";
        for (const ThreadBalance::SiteTimes& site : balance.siteTimes()) {
            std::string name = site.name;
            std::replace(name.begin(), name.end(), '"', '\'');
            out << site.busy << ',' << site.idle << ',' << site.shareOfFirst << ",\"" << name
                << "\"\n";
        }
        if (!out) {
            std::fprintf(stderr, "keelson-batch: cannot write the loop site times to %s\n",
                         sitesFile);
        }
    }
    std::printf("results:  %s\n", fs::absolute(run->resultsDirectory()).string().c_str());
    std::printf("fields:   %s\n", fs::absolute(run->fieldsCollection()).string().c_str());
    std::printf("monitors: %s\n", fs::absolute(run->monitorsFile()).string().c_str());
    std::printf("log:      %s\n", fs::absolute(run->logFile()).string().c_str());
    for (const fs::path& f : figureFiles) std::printf("figure:   %s\n", fs::absolute(f).string().c_str());
    if (!completed) return kExitInterrupted;
    return figureFailures > 0 ? kExitFigure : 0;
}

int renderCommand(const std::vector<std::string>& args)
{
    fs::path resultsDir, outputDir;
    std::vector<std::string> specs;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--figure") specs.push_back(takeValue(args, i));
        else if (args[i] == "--output") outputDir = takeValue(args, i);
        else if (!args[i].empty() && args[i][0] == '-') throw UsageError("unknown option " + args[i]);
        else if (resultsDir.empty()) resultsDir = args[i];
        else throw UsageError("more than one results folder given");
    }
    if (resultsDir.empty()) throw UsageError("no results folder given");
    if (specs.empty()) throw UsageError("no --figure given");
    if (outputDir.empty()) outputDir = results::figuresDirectory(resultsDir);
    int status = 0;
    for (const std::string& text : specs) {
        try {
            std::fprintf(stderr, "keelson-batch: drawing %s\n", text.c_str());
            const fs::path out = drawFigure(resultsDir, text, FigureTarget::folder(outputDir));
            std::printf("figure: %s\n", out.string().c_str());
        } catch (const std::invalid_argument& e) {
            std::fprintf(stderr, "keelson-batch render: %s\n", e.what());
            status = 1;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "keelson-batch render: %s\n", e.what());
            status = kExitFigure;
        }
    }
    return status;
}

int checkCommand(const std::vector<std::string>& args)
{
    if (args.size() != 1) throw UsageError("check takes one case file");
    try {
        const nlohmann::json doc = loadCase(args[0]);
        CaseRunOptions options;
        options.createOutputs = false;  // a check writes nothing
        options.log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
        CaseRun run(doc, args[0], options);
        std::printf("%s: valid; %d cells, %zu patches\n", args[0].c_str(), run.mesh().nCells(),
                    run.mesh().patches().size());
        return 0;
    } catch (const CaseError& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return e.exitCode();
    } catch (const CaseSetupError& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return kExitSetup;
    }
}

}  // namespace keelson::batch
