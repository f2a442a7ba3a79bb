#include "hexswarm/doctor/kernel_probe.h"

#include <vector>

namespace hexswarm::doctor {
namespace {

std::string Joined(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) out += (out.empty() ? "" : " ") + a;
  return out;
}

std::string FirstLine(const std::string& text) {
  const auto end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

Feature Try(HostProbe& probe, const std::vector<std::string>& argv) {
  Feature f;
  f.command = Joined(argv);
  const ProbeOutput out = probe.Run(argv);
  f.present = out.status == 0;
  if (!f.present) {
    f.output = FirstLine(out.text);
    if (f.output.empty()) f.output = "exit status " + std::to_string(out.status);
  }
  return f;
}

Feature NotTried(const std::string& why) {
  Feature f;
  f.output = why;
  return f;
}

}  // namespace

KernelFeatures ProbeKernel(HostProbe& probe) {
  KernelFeatures k;
  const std::string ns = "hxdoctor" + std::to_string(probe.Pid());
  const std::string a = "hxd" + std::to_string(probe.Pid() % 100000) + "a";
  const std::string b = "hxd" + std::to_string(probe.Pid() % 100000) + "b";
  probe.Run({"ip", "netns", "del", ns});  // a leftover of a killed probe
  k.netns = Try(probe, {"ip", "netns", "add", ns});
  if (!k.netns.present) {
    k.veth = k.tbf = k.netem = NotTried("not tried: no network namespace");
    return k;
  }
  k.veth = Try(probe, {"ip", "-n", ns, "link", "add", a, "type", "veth", "peer", "name", b});
  if (k.veth.present) {
    k.tbf = Try(probe, {"tc", "-n", ns, "qdisc", "add", "dev", b, "root", "tbf", "rate",
                        "1mbit", "burst", "32kbit", "latency", "400ms"});
    k.netem = Try(probe, {"tc", "-n", ns, "qdisc", "add", "dev", a, "root", "netem", "delay",
                          "1ms"});
  } else {
    k.tbf = k.netem = NotTried("not tried: no veth pair");
  }
  probe.Run({"ip", "netns", "del", ns});
  return k;
}

std::string NetemAbsentText(const Feature& netem) {
  std::string text = "the kernel has no netem qdisc";
  if (!netem.command.empty()) {
    text += " (probe: '" + netem.command + "' said '" + netem.output + "')";
  } else if (!netem.output.empty()) {
    text += " (" + netem.output + ")";
  }
  return text +
         "; load it with 'modprobe sch_netem' (Debian's kernels ship it in the "
         "linux-image package; a kernel built without CONFIG_NET_SCH_NETEM cannot)";
}

}  // namespace hexswarm::doctor
