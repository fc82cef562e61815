// keelson-batch: the headless front end. Runs cases, draws figures off-screen (OSMesa, in
// the child keelson-figures: app/batch/FigureProcess.h) and converts cases, with progress
// on stderr and documented exit codes (--help).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "app/ProcessMemory.h"
#include "app/batch/BatchCommands.h"
#include "app/batch/DomainCommand.h"
#include "app/batch/HydrostaticsCommand.h"
#include "app/batch/OpenFoamCommands.h"

namespace {

const char* kUsage =
    "Usage: keelson-batch COMMAND [OPTIONS]\n"
    "\n"
    "Commands:\n"
    "  run CASE.json [--figures] [--threads N] [--results DIR] [--end-time T]\n"
    "        Run a case headless. Writes fields (VTU + PVD), monitors.csv, log.txt and,\n"
    "        with --figures, the case's figures (PNG) into the results folder.\n"
    "  render RESULTS --figure SPEC [--figure SPEC ...] [--output DIR]\n"
    "        Draw figures of a results folder without rerunning, e.g.\n"
    "        --figure kind=slice,field=alpha,time=0.4,size=1600x1000\n"
    "        (kinds: surface, slice, residuals, forces, motions, waterVolume, monitors,\n"
    "        comparison; see the README for every key).\n"
    "  check CASE.json\n"
    "        Validate a case file and build its mesh; prints a summary.\n"
    "  hydrostatics CASE.json [--drafts FROM:TO:STEP] [--output FILE.csv] [--hull NAME]\n"
    "        [--trim DEG] [--heel DEG] [--kg M] [--mass KG --lcg M]\n"
    "        Hydrostatic table of the hull in /geometry/surfaces (the surface named hull,\n"
    "        or the only one) against the draft above the keel [m] (default: ten drafts\n"
    "        up to the hull's depth), as CSV (default CASE-NAME-hydrostatics.csv next to\n"
    "        the case). Trim bow down +, heel starboard down +; --kg (G above the keel)\n"
    "        adds GM; with --mass, --lcg (x of G) and --kg also the floating draft and trim.\n"
    "  domain CASE.json [--hull NAME]\n"
    "        The towing-tank domain the case's /domain proposes around its hull: hull\n"
    "        particulars, speed (U, Fr, Re), the box, its patches and their conditions, and\n"
    "        the proposed refinement regions.\n"
    "  export-openfoam CASE.json DIR [--ranks N] [--binary]\n"
    "        Write the case as an interFoam case of OpenFOAM v1912 into the new folder DIR:\n"
    "        its mesh and initial fields, conditions, fluids, schemes and solver settings,\n"
    "        monitors as function objects, a decomposeParDict for N MPI ranks (default 1)\n"
    "        and DIR/Allrun to run it. Mesh and fields in binary with --binary.\n"
    "  import-openfoam FOAMCASE RESULTS [--name NAME]\n"
    "        Read an interFoam run (its time folders; reconstructPar a parallel one\n"
    "        first) into the new results folder RESULTS, as a run of case NAME (default:\n"
    "        the case folder's name), for render, ParaView and the GUI.\n"
    "\n"
    "Options:\n"
    "  --help       this text\n"
    "  --version    the version\n"
    "\n"
    "Exit status:\n"
    "  0   success\n"
    "  1   usage error or an unexpected failure\n"
    "  2   a file cannot be read or written\n"
    "  3   malformed JSON             4  unsupported case version\n"
    "  5   missing required key       6  unknown key\n"
    "  7   wrong type                 8  value out of range\n"
    "  9   invalid value              10 inconsistent case\n"
    "  11  other schema violation\n"
    "  12  the case cannot be set up (mesh, patches, conditions)\n"
    "  13  the run diverged (the last good written state is kept)\n"
    "  14  a figure could not be drawn (e.g. no OSMesa context)\n"
    "  15  a surface file cannot be imported    16 the hull is not closed\n"
    "  17  no free-floating equilibrium (the hull sinks, or no convergence)\n"
    "  130 interrupted (SIGINT/SIGTERM); the state at the stop is written\n";

std::atomic<bool> gStop{false};

void onSignal(int) { gStop.store(true); }

}  // namespace

int main(int argc, char** argv)
{
    keelson::app::keepFreedMemoryForReuse();
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::fputs(kUsage, stderr);
        return 1;
    }
    if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::fputs(kUsage, stdout);
        return 0;
    }
    if (args[0] == "--version") {
        std::printf("keelson-batch %s\n", KEELSON_VERSION);
        return 0;
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const std::string command = args[0];
    args.erase(args.begin());
    try {
        if (command == "run") return keelson::batch::runCommand(args, gStop);
        if (command == "render") return keelson::batch::renderCommand(args);
        if (command == "check") return keelson::batch::checkCommand(args);
        if (command == "hydrostatics") return keelson::batch::hydrostaticsCommand(args);
        if (command == "domain") return keelson::batch::domainCommand(args);
        if (command == "export-openfoam") return keelson::batch::exportOpenFoamCommand(args);
        if (command == "import-openfoam") return keelson::batch::importOpenFoamCommand(args);
    } catch (const keelson::batch::UsageError& e) {
        std::fprintf(stderr, "keelson-batch %s: %s\n(keelson-batch --help lists the options)\n",
                     command.c_str(), e.what());
        return 1;
    }
    std::fprintf(stderr, "keelson-batch: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return 1;
}
