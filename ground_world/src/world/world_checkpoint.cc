#include "hexswarm/world/world_checkpoint.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

constexpr char kMagic[] = "hexswarm-world-checkpoint 1";

template <typename T>
void Line(std::ostringstream* out, const char* key, const std::vector<T>& values) {
  *out << key;
  for (const T& v : values) *out << ' ' << v;
  *out << '\n';
}

template <typename T>
std::vector<T> Values(std::istringstream* in) {
  std::vector<T> out;
  T v;
  while (*in >> v) out.push_back(v);
  return out;
}

}  // namespace

std::string CheckpointText(const WorldRun::State& s) {
  std::ostringstream out;
  out << kMagic << '\n'
      << "step " << s.step << '\n'
      << "refused_moves " << s.refused_moves << '\n'
      << "steps_to_90pct " << s.steps_to_90pct << '\n'
      << "hash " << s.hash << '\n';
  Line(&out, "positions", s.positions);
  Line(&out, "visits", s.visits);
  Line(&out, "path_lengths", s.path_lengths);
  return out.str();
}

WorldRun::State ParseCheckpoint(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  if (!std::getline(lines, line) || line != kMagic) {
    throw ConfigError("checkpoint", "'" + line + "'", std::string("a file starting with '") + kMagic + "'");
  }
  WorldRun::State s;
  int seen = 0;
  while (std::getline(lines, line)) {
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "step") {
      in >> s.step;
    } else if (key == "refused_moves") {
      in >> s.refused_moves;
    } else if (key == "steps_to_90pct") {
      in >> s.steps_to_90pct;
    } else if (key == "hash") {
      in >> s.hash;
    } else if (key == "positions") {
      s.positions = Values<CellIndex>(&in);
    } else if (key == "visits") {
      s.visits = Values<std::uint32_t>(&in);
    } else if (key == "path_lengths") {
      s.path_lengths = Values<std::uint32_t>(&in);
    } else {
      throw ConfigError("checkpoint", "'" + key + "'", "step, refused_moves, steps_to_90pct, hash, "
                                                       "positions, visits, path_lengths");
    }
    ++seen;
  }
  if (seen != 7) throw ConfigError("checkpoint", std::to_string(seen) + " keys", "all 7 keys");
  return s;
}

void SaveCheckpoint(const std::string& path, const WorldRun::State& state) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << CheckpointText(state);
    if (!out) throw Error("world: cannot write checkpoint " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw Error("world: cannot rename " + tmp + " to " + path);
}

WorldRun::State LoadCheckpoint(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("resume", "'" + path + "'", "a readable checkpoint file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseCheckpoint(text.str());
}

}  // namespace hexswarm
