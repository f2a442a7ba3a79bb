#include "hexswarm/sweep/python_plots.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <filesystem>

#include "hexswarm/core/errors.h"

#ifndef HEXSWARM_PLOTS_DIR
#define HEXSWARM_PLOTS_DIR "ground_world/plots"
#endif

namespace hexswarm::sweep {
namespace {

namespace fs = std::filesystem;

// Exit status of argv[0] run with argv; -1 if it could not be started.
int Spawn(const std::vector<std::string>& argv, bool quiet) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);  // or the child would flush our buffers again
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    if (quiet) {
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, STDOUT_FILENO);
      dup2(null, STDERR_FILENO);
    }
    execvp(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string PythonInterpreter() {
  if (const char* env = std::getenv("HEXSWARM_PYTHON"); env != nullptr && *env) return env;
  if (fs::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

std::string PlotsDir() {
  if (const char* env = std::getenv("HEXSWARM_PLOTS_DIR"); env != nullptr && *env) return env;
  return HEXSWARM_PLOTS_DIR;
}

void RunPlotScript(const std::string& script, const std::vector<std::string>& args) {
  const std::string python = PythonInterpreter();
  const std::string path = (fs::path(PlotsDir()) / script).string();
  if (!fs::exists(path)) {
    throw Error("plot script " + path + " not found (set HEXSWARM_PLOTS_DIR to ground_world/plots)");
  }
  const int probe = Spawn({python, "-c", "import matplotlib, numpy"}, true);
  if (probe != 0) {
    throw Error("figures need Python 3 with matplotlib and numpy, but '" + python +
                (probe == 127 ? "' was not found" : "' cannot import them") +
                "; install them with: apt-get install python3-matplotlib python3-numpy "
                "python3-scipy (or set HEXSWARM_PYTHON to an interpreter that has them)");
  }
  std::vector<std::string> argv = {python, path};
  argv.insert(argv.end(), args.begin(), args.end());
  const int rc = Spawn(argv, false);
  if (rc != 0) throw Error(script + " failed (exit code " + std::to_string(rc) + ")");
}

void DrawSweepFigures(const std::string& sweep_dir) {
  RunPlotScript("sweep_figures.py", {sweep_dir});
  RunPlotScript("sweep_stats.py", {sweep_dir});
}

}  // namespace hexswarm::sweep
