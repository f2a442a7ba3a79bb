#include "fault_kinds.h"

#include "hexswarm/core/errors.h"

namespace hexswarm::drill {
namespace {

DomainName ParseDomain(const std::string& text, const std::string& key) {
  if (text == "short_range") return DomainName::kShortRange;
  if (text == "long_range") return DomainName::kLongRange;
  if (text == "control") return DomainName::kControl;
  throw ConfigError(key, "'" + text + "'", "short_range, long_range, control");
}

std::vector<FaultHandler> MakeHandlers() {
  std::vector<FaultHandler> all = NetworkFaultHandlers();
  for (const FaultHandler& h : NetemFaultHandlers()) all.push_back(h);
  for (const FaultHandler& h : ProcessFaultHandlers()) all.push_back(h);
  return all;
}

}  // namespace

FaultArgs::FaultArgs(const YAML::Node& body, std::size_t index, std::string name)
    : body_(body.IsMap() ? body : YAML::Node(YAML::NodeType::Map)),
      index_(index),
      name_(std::move(name)) {}

std::string FaultArgs::Key(const std::string& key) const {
  return "faults[" + std::to_string(index_) + "]." + name_ + "." + key;
}

void FaultArgs::Only(const std::set<std::string>& allowed) const {
  for (const auto& item : body_) {
    const auto key = item.first.as<std::string>();
    if (allowed.count(key) == 0) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw ConfigError(Key(key), "(unknown key)", list);
    }
  }
}

int FaultArgs::Percent(const std::string& key, int fallback) const {
  if (!Has(key)) return fallback;
  const int value = YamlAs<int>(body_[key], Key(key), "an integer percent 0..100");
  if (value < 0 || value > 100) throw ConfigError(Key(key), std::to_string(value), "0..100");
  return value;
}

double FaultArgs::PositiveSeconds(const std::string& key, double fallback) const {
  const std::string what = "seconds, a number > 0 and at most 3600";
  const double value = Has(key) ? YamlAs<double>(body_[key], Key(key), what) : fallback;
  if (!(value > 0 && value <= 3600)) throw ConfigError(Key(key), std::to_string(value), what);
  return value;
}

std::vector<DomainName> FaultArgs::Domains(std::vector<DomainName> fallback) const {
  if (!Has("domains")) return fallback;
  std::vector<DomainName> out;
  for (const auto& d : YamlAs<std::vector<std::string>>(body_["domains"], Key("domains"),
                                                     "a list of domain names")) {
    out.push_back(ParseDomain(d, Key("domains")));
  }
  return out;
}

std::string FaultArgs::Text(const std::string& key, const std::string& what) const {
  if (!Has(key)) throw ConfigError(Key(key), "(missing)", what);
  return YamlAs<std::string>(body_[key], Key(key), what);
}

std::vector<std::vector<std::string>> FaultArgs::Groups() const {
  const std::string what = "two or more lists of hosts";
  if (!Has("groups")) throw ConfigError(Key("groups"), "(missing)", what);
  return YamlAs<std::vector<std::vector<std::string>>>(body_["groups"], Key("groups"), what);
}

const std::vector<FaultHandler>& FaultHandlers() {
  static const auto* handlers = new std::vector<FaultHandler>(MakeHandlers());
  return *handlers;
}

const FaultHandler* HandlerNamed(const std::string& name) {
  for (const FaultHandler& h : FaultHandlers()) {
    if (name == h.name) return &h;
  }
  return nullptr;
}

const FaultHandler& HandlerFor(FaultKind kind) {
  for (const FaultHandler& h : FaultHandlers()) {
    if (h.kind == kind) return h;
  }
  throw Error("drill: no handler for fault kind " + std::to_string(static_cast<int>(kind)));
}

}  // namespace hexswarm::drill
