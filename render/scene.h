// From a scenario and its recording to what viz/ draws (layer render/): the
// scene (dimensions, meshes, colours, terrain) and the poses with the hip where
// the run had it: recorded (mode walk, with the ground reaction), on the
// prescribed path (mode swing), fixed (bench).
#pragma once

#include <vector>

#include "biomech/run.h"
#include "viz/viz.h"

namespace mrknee::render {

viz::SceneDesc sceneOf(const biomech::Scenario& s);
std::vector<viz::Pose> posesOf(const biomech::RunResult& r);
// Where the hip was (swing replays: on their prescribed path); walking, where the
// sound foot is drawn (on its way between footprints in its swing).
void placeHip(const biomech::Scenario& s, std::vector<viz::Pose>& poses, const gaits::GaitCurves* gait = nullptr);

}  // namespace mrknee::render
