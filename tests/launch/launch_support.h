// Helpers of the launcher tests: run a command with its output captured
// (bounded; the process helper, hexswarm/app/process.h), find processes by a
// word of their command line (/proc), and give each test its own DDS domains
// and run name.
#ifndef HEXSWARM_TESTS_LAUNCH_LAUNCH_SUPPORT_H_
#define HEXSWARM_TESTS_LAUNCH_LAUNCH_SUPPORT_H_

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace hexswarm::testing {

struct Naming {
  int domain_base;
  std::string run_name;  // unique: also how the test finds its processes
};
// From the test's name and this process's id.
Naming NamingFor(const std::string& test_name);

struct Started {
  pid_t pid = -1;
  int out_fd = -1;
  int err_fd = -1;
};
Started Spawn(const std::vector<std::string>& argv);

struct Finished {
  bool exited = false;   // false: killed after the timeout
  int exit_code = -1;    // when exited normally
  int signal = 0;        // when killed by a signal
  std::string out;
  std::string err;
};
// Reads both outputs until the process ends; SIGKILLs it after `timeout`.
Finished Collect(const Started& child, std::chrono::seconds timeout);

// Processes (other than this one) whose command line contains `word`.
std::vector<pid_t> ProcessesMentioning(const std::string& word);
// True once none remains, false if some still do after `timeout`.
bool NoneRemain(const std::string& word, std::chrono::seconds timeout);

}  // namespace hexswarm::testing

#endif  // HEXSWARM_TESTS_LAUNCH_LAUNCH_SUPPORT_H_
