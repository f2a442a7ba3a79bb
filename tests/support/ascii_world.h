// Hand-made worlds for tests, drawn as text: '#' obstacle, '.' free,
// 'A'..'Z' a free cell where drone 0..25 starts.
#ifndef HEXSWARM_TESTS_SUPPORT_ASCII_WORLD_H_
#define HEXSWARM_TESTS_SUPPORT_ASCII_WORLD_H_

#include <map>
#include <string>
#include <vector>

#include "hexswarm/core/grid.h"

namespace hexswarm::testing {

struct AsciiWorld {
  GridSpec spec;
  std::vector<char> obstacles;
  std::vector<CellIndex> starts;
};

inline AsciiWorld ParseAscii(const std::vector<std::string>& rows, GridKind kind,
                             int subarea) {
  AsciiWorld w;
  w.spec.kind = kind;
  w.spec.height = static_cast<int>(rows.size());
  w.spec.width = static_cast<int>(rows.at(0).size());
  w.spec.subarea = subarea;
  std::map<char, CellIndex> drones;
  for (int y = 0; y < w.spec.height; ++y) {
    for (int x = 0; x < w.spec.width; ++x) {
      const char ch = rows[y].at(x);
      w.obstacles.push_back(ch == '#' ? 1 : 0);
      if (ch >= 'A' && ch <= 'Z') drones[ch] = y * w.spec.width + x;
    }
  }
  for (const auto& entry : drones) w.starts.push_back(entry.second);
  return w;
}

}  // namespace hexswarm::testing

#endif  // HEXSWARM_TESTS_SUPPORT_ASCII_WORLD_H_
