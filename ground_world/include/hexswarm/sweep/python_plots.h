// The figures are drawn by matplotlib scripts in ground_world/plots/; C++
// writes the data and runs them. The interpreter is $HEXSWARM_PYTHON, else
// /usr/bin/python3 (Debian's, which has python3-matplotlib), else python3 on
// PATH; the scripts are in $HEXSWARM_PLOTS_DIR, else the installed or the
// source tree's (install_paths::PlotsDir).
#ifndef HEXSWARM_SWEEP_PYTHON_PLOTS_H_
#define HEXSWARM_SWEEP_PYTHON_PLOTS_H_

#include <string>
#include <vector>

namespace hexswarm::sweep {

std::string PythonInterpreter();
std::string PlotsDir();

// Throws Error with what to install if the interpreter, matplotlib, numpy,
// scipy or the script is missing.
void CheckPlotPrerequisites(const std::string& script = "sweep_figures.py");

// Throws as CheckPlotPrerequisites, or Error if the script fails.
void RunPlotScript(const std::string& script, const std::vector<std::string>& args);

// A complete sweep directory's figures (<dir>/figures/*.png, *.svg) and its
// claims report (<dir>/claims.md, <dir>/claims.json).
void DrawSweepFigures(const std::string& sweep_dir);

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_SWEEP_PYTHON_PLOTS_H_
