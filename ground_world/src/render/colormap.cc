#include "colormap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace hexswarm::render {
namespace {

// ColorBrewer YlOrRd, 9 classes.
constexpr std::array<Rgb, 9> kYlOrRd = {{{1.000, 1.000, 0.800},
                                        {1.000, 0.929, 0.627},
                                        {0.996, 0.851, 0.463},
                                        {0.996, 0.698, 0.298},
                                        {0.992, 0.553, 0.235},
                                        {0.988, 0.306, 0.165},
                                        {0.890, 0.102, 0.110},
                                        {0.741, 0.000, 0.149},
                                        {0.502, 0.000, 0.149}}};

Rgb FromHsv(double h, double s, double v) {
  const double c = v * s;
  const double hp = std::fmod(h, 1.0) * 6.0;
  const double x = c * (1 - std::fabs(std::fmod(hp, 2.0) - 1));
  Rgb out;
  if (hp < 1) out = {c, x, 0};
  else if (hp < 2) out = {x, c, 0};
  else if (hp < 3) out = {0, c, x};
  else if (hp < 4) out = {0, x, c};
  else if (hp < 5) out = {x, 0, c};
  else out = {c, 0, x};
  const double m = v - c;
  return {out.r + m, out.g + m, out.b + m};
}

}  // namespace

Rgb YlOrRd(double t) {
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(kYlOrRd.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(t), kYlOrRd.size() - 2);
  const double f = t - static_cast<double>(i);
  const Rgb& a = kYlOrRd[i];
  const Rgb& b = kYlOrRd[i + 1];
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

Rgb DroneColour(int id) {
  constexpr double kGolden = 0.6180339887498949;  // spreads successive ids apart
  return FromHsv(0.58 + kGolden * id, 0.75, 0.85);
}

}  // namespace hexswarm::render
