// The library API's pictures (api/mrknee.h): render/'s still pictures (the
// command line's) of a run held in memory.
#include "api/mrknee.h"
#include "base/errors.h"
#include "render/picture.h"
#include "render/scene.h"

namespace mrknee::api {

viz::Image render(const Simulation& sim, const RenderRequest& r) {
  if (r.strobe < 0 || r.strobe > 100) throw InputError("strobe: expected 0 (a frame) or 1 to 100 instants");
  if (r.at_percent > 100) throw InputError("at_percent: expected 0 to 100 (or < 0 for the peak flexion)");
  if (r.width < 16 || r.width > 8192 || r.height < 16 || r.height > 8192)
    throw InputError("width, height: expected 16 to 8192 pixels");
  if (r.samples < 1 || r.samples > 16) throw InputError("samples: expected 1 to 16");
  // Checked here in the request's words (render/ names the command line's --cycle).
  if (r.cycle < 0 || r.cycle > sim.scenario.sim.cycles)
    throw InputError("cycle " + std::to_string(r.cycle) + ": the run has cycles 1 to " +
                     std::to_string(sim.scenario.sim.cycles) + " (0: the last)");
  render::PictureOptions o;  // the command line's defaults, then the request
  o.at_percent = r.at_percent;
  o.strobe = r.strobe;
  o.from_percent = r.from_percent, o.to_percent = r.to_percent;
  o.cycle = r.cycle;
  o.width = r.width, o.height = r.height, o.samples = r.samples;
  o.view = r.view, o.background = r.background;
  o.no_overlay = !r.overlay, o.no_ghost = !r.ghost, o.no_markers = !r.markers;
  try {
    return render::renderStill(o, sim.scenario, render::posesOf(sim.result));
  } catch (const viz::BadInput& e) {  // a view, a colour, a mesh: bad input all
    throw InputError(e.what());
  }
}

}  // namespace mrknee::api
