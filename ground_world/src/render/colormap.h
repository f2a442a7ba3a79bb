// Colours of a map picture: the visit heat (ColorBrewer's YlOrRd, as the
// paper's figures) and one hue per drone.
#ifndef HEXSWARM_RENDER_COLORMAP_H_
#define HEXSWARM_RENDER_COLORMAP_H_

namespace hexswarm::render {

struct Rgb {
  double r = 0;
  double g = 0;
  double b = 0;
};

// t in [0, 1], yellow to dark red.
Rgb YlOrRd(double t);
// Well separated hues for drone ids.
Rgb DroneColour(int id);

}  // namespace hexswarm::render

#endif  // HEXSWARM_RENDER_COLORMAP_H_
