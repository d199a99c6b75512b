// The seed's inverse model of the MR damper: a BP (back-propagation) neural
// network from (piston displacement, velocity, damping force) to coil current,
// trained on samples of the forward adjustable-sigmoid law (Zuo et al. 2021,
// section 3.4). Units as in sigmoid.h: mm, mm/s, N, A.
#pragma once

#include <string>
#include <vector>

#include "actuators/sigmoid.h"

namespace mrknee::actuators {

struct BpnnConfig {
  int hidden = 8;                  // tanh neurons per hidden layer (at most 64)
  int hidden_layers = 2;           // 1 or 2; two fit the law's sharp switch at u = 0 far better
  int train_samples = 2000;
  int validation_samples = 10000;  // many: the error's tail is thin and lives near u = 0
  unsigned seed = 1;               // every random draw comes from mt19937_64 streams of this seed
  double x_range_mm = 25;          // samples x in [-x_range, x_range]
  double v_range_mm_s = 250;       // v in [-v_range, v_range]
  double min_gain_n_per_a = 20;    // the domain: |dF/dI| >= this, 1 N per 0.05 A (see bpnn.cpp)
  int iterations = 400;            // Levenberg-Marquardt steps
};

struct BpnnReport {
  // |I_net - I_true| (A) on the training samples inside the domain (training
  // also draws some just outside it, see bpnn.cpp).
  double train_max_error_a = 0, train_rms_error_a = 0;
  double validation_max_error_a = 0, validation_rms_error_a = 0;  // on held-out samples (another stream)
  // Train max / i_max. The seed reports a max training error of 0.026 without a
  // unit (Zuo et al. 2021, section 3.4): in A or normalised, so both are given.
  double train_max_error_normalized = 0;
  bool from_cache = false;
  std::string cache_file;
};

struct BpnnSample {
  double x_mm, v_mm_s, force_n, current_a;
};
// n samples of the forward law on cfg's domain from random stream `stream` of
// cfg.seed (training uses 1, validation 2, initial weights 3; tests may use more).
std::vector<BpnnSample> bpnnSamples(const SigmoidParams& p, double i_max_a, const BpnnConfig& cfg, int n,
                                    unsigned stream);

class BpnnInverse {
 public:
  // Trains, or loads the identical network from cache_dir ("" = no cache) when a
  // file for the same (p, i_max, cfg) is there; corrupt or mismatching files are
  // ignored and rewritten.
  static BpnnInverse trainOrLoad(const SigmoidParams& p, double i_max_a, const BpnnConfig& cfg,
                                 const std::string& cache_dir);
  double rawCurrent(double force_n, double x_mm, double v_mm_s) const;  // clamped to [0, i_max]
  const BpnnReport& report() const { return report_; }

 private:
  static constexpr int kMaxWidth = 64;
  std::vector<int> sizes_;   // layer widths, input (3) to output (1)
  std::vector<double> w_;    // per layer: weights (row-major, out x in), then biases
  double scale_[4] = {1, 1, 1, 1};  // x, v, F input scales; i_max
  BpnnReport report_;
  friend struct BpnnAccess;
};

// Passivity and reachability exactly as sigmoidInverse decides them; inside the
// reachable range the current comes from the network (also where |dF/dI| is
// below min_gain: the net extrapolates there, where the force hardly fixes the
// current anyway), outside it 0 or i_max.
InverseResult bpnnInverse(const BpnnInverse& net, const SigmoidParams& p, double force_n, double x_mm,
                          double v_mm_s, double i_max_a);

// $MRKNEE_CACHE_DIR, else $XDG_CACHE_HOME/mrknee, else $HOME/.cache/mrknee, else "".
std::string defaultBpnnCacheDir();

}  // namespace mrknee::actuators
