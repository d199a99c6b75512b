// A stance's ground reaction against the measured one (Camargo et al. 2021,
// biomech/grf_data.h): the RMS difference over the stance, time-normalised.
#pragma once

#include <vector>

namespace mrknee::biomech {

struct StanceGrfRms {
  double vertical_bw = 0, fore_aft_bw = 0;
};

// t_s: the stance's sample times, from contact onset to contact end (increasing);
// vertical_bw, fore_aft_bw: the prosthetic foot's reaction at those times, body
// weights, fore-aft + forward (the data's convention). The stance is resampled
// linearly at 0, 1, ..., 100 % of its duration; s % of stance is compared with the
// measured curve at the walking speed at the same fraction of *its* stance,
// measuredGrf(speed, s / 100 * measuredStanceFraction(speed)), since the data are
// indexed by the gait cycle (0 = that leg's contact onset, Camargo's >20 N). The
// RMS is over those 101 points. Fewer than 2 samples or no duration: zeros.
StanceGrfRms stanceGrfRms(const std::vector<double>& t_s, const std::vector<double>& vertical_bw,
                          const std::vector<double>& fore_aft_bw, double speed_mps);

}  // namespace mrknee::biomech
