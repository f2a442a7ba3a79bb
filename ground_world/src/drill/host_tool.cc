#include "host_tool.h"

#include <fstream>
#include <sstream>

#include "hexswarm/core/errors.h"

namespace hexswarm::drill {
namespace {

int RunChild(const std::vector<std::string>& argv, const std::string& input,
             const std::string& log_path) {
  return process::Run(LoggedCommand(argv, log_path, input));
}

}  // namespace

process::Spec LoggedCommand(const std::vector<std::string>& argv, const std::string& log_path,
                            const std::string& input, const std::string& stdout_path) {
  process::Spec spec;
  spec.argv = argv;
  spec.input = input;
  spec.err = log_path.empty() ? process::Sink::Null() : process::Sink::Append(log_path);
  spec.out = stdout_path.empty() ? spec.err : process::Sink::Truncate(stdout_path);
  return spec;
}

HostTool::HostTool(std::string tool, std::string run, std::string dir)
    : tool_(std::move(tool)), run_(std::move(run)), dir_(std::move(dir)), log_(dir_ + "/hosts.log") {}

std::vector<std::string> HostTool::Verb(const std::string& verb) const {
  return {tool_, verb, "--run", run_};
}

void HostTool::Up(const std::vector<std::string>& hosts, const std::string& discovery) {
  std::string list;
  for (const auto& h : hosts) list += (list.empty() ? "" : " ") + h;
  auto argv = Verb("up");
  argv.insert(argv.end(), {"--hosts", list, "--dir", dir_, "--discovery", discovery});
  if (RunChild(argv, "", log_) != 0) {
    throw Error("drill: '" + process::ShellQuote(argv) + "' failed; see " + log_);
  }
  std::ifstream tsv(dir_ + "/hosts.tsv");
  std::string line;
  hosts_.clear();
  while (std::getline(tsv, line)) {
    std::istringstream fields(line);
    HostInfo info;
    std::string ns;
    fields >> info.name >> ns >> info.address;
    if (!info.name.empty()) hosts_.push_back(info);
  }
  if (hosts_.size() != hosts.size()) {
    throw Error("drill: " + dir_ + "/hosts.tsv lists " + std::to_string(hosts_.size()) +
                " hosts, expected " + std::to_string(hosts.size()));
  }
}

void HostTool::Down() {
  try {
    RunChild(Verb("down"), "", log_);
  } catch (const Error&) {
  }
}

int HostTool::InNetns(const HostCommand& command) {
  auto argv = Verb("netns");
  argv.push_back(command.host);
  argv.push_back("--");
  argv.insert(argv.end(), command.argv.begin(), command.argv.end());
  return RunChild(argv, command.input, log_);
}

pid_t HostTool::Start(const std::string& host, const std::vector<std::string>& argv,
                      const std::string& log_path, const std::string& stdout_path) {
  auto full = Verb("exec");
  full.push_back(host);
  full.push_back("--");
  full.insert(full.end(), argv.begin(), argv.end());
  return process::Start(LoggedCommand(full, log_path, "", stdout_path)).pid;
}

void HostTool::Kill(const std::string& host) {
  auto argv = Verb("kill");
  argv.push_back(host);
  RunChild(argv, "", log_);
}

}  // namespace hexswarm::drill
