#include "actuators/bpnn.h"

#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace mrknee::actuators {

namespace {
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// mt19937_64 and seed_seq are fully specified by the standard; the uniform
// distributions are not, so the conversion to [0, 1) is done here: the same
// samples and weights with any standard library.
struct Stream {
  std::mt19937_64 rng;
  Stream(unsigned seed, unsigned stream) {
    std::seed_seq seq{seed, stream};
    rng.seed(seq);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * ((rng() >> 11) * 0x1.0p-53); }
};

double gainAt(const SigmoidParams& p, double x, double v) {
  return p.b1_n_per_a * std::tanh(0.5 * p.a_s_per_mm * (v + p.k_per_s * x)) + p.b2_n_per_a;
}

std::vector<int> layerSizes(const BpnnConfig& cfg) {
  std::vector<int> s{3};
  for (int l = 0; l < cfg.hidden_layers; ++l) s.push_back(cfg.hidden);
  s.push_back(1);
  return s;
}

size_t paramCount(const std::vector<int>& s) {
  size_t n = 0;
  for (size_t l = 1; l < s.size(); ++l) n += static_cast<size_t>(s[l]) * (s[l - 1] + 1);
  return n;
}

// Forward pass over the columns of `in` (3 x N, normalised); acts[l] are the
// layer outputs, acts.back() the linear output (1 x N).
void forward(const std::vector<int>& s, const double* w, const Eigen::MatrixXd& in, std::vector<Eigen::MatrixXd>& acts) {
  acts.resize(s.size());
  acts[0] = in;
  for (size_t l = 1; l < s.size(); ++l) {
    Eigen::Map<const RowMat> W(w, s[l], s[l - 1]);
    Eigen::Map<const Eigen::VectorXd> b(w + s[l] * s[l - 1], s[l]);
    w += s[l] * (s[l - 1] + 1);
    acts[l] = (W * acts[l - 1]).colwise() + b;
    if (l + 1 < s.size()) acts[l] = acts[l].array().tanh().matrix();
  }
}

// d(output)/d(weights) for every sample: the N x P Jacobian, by back-propagation.
Eigen::MatrixXd jacobian(const std::vector<int>& s, const double* w, const std::vector<Eigen::MatrixXd>& acts) {
  const Eigen::Index n = acts[0].cols();
  Eigen::MatrixXd J(n, paramCount(s));
  std::vector<size_t> off(s.size(), 0);
  for (size_t l = 2; l < s.size(); ++l) off[l] = off[l - 1] + s[l - 1] * (s[l - 2] + 1);
  Eigen::MatrixXd delta = Eigen::MatrixXd::Ones(1, n);
  for (size_t l = s.size() - 1; l >= 1; --l) {
    const Eigen::MatrixXd& a = acts[l - 1];
    for (int i = 0; i < s[l]; ++i) {
      for (int j = 0; j < s[l - 1]; ++j)
        J.col(off[l] + i * s[l - 1] + j) = (delta.row(i).array() * a.row(j).array()).transpose();
      J.col(off[l] + s[l] * s[l - 1] + i) = delta.row(i).transpose();
    }
    if (l == 1) break;
    Eigen::Map<const RowMat> W(w + off[l], s[l], s[l - 1]);
    delta = ((W.transpose() * delta).array() * (1.0 - a.array().square())).matrix();
  }
  return J;
}

// Levenberg-Marquardt on the squared output error, with MATLAB trainlm's
// schedule (the seed does not name its trainer): mu down 10x on a step that
// lowers the error, up 10x and retry on one that does not. Single-threaded
// Eigen, fixed order: the same bits on every run.
void trainLm(const std::vector<int>& s, std::vector<double>& w, const Eigen::MatrixXd& in, const Eigen::RowVectorXd& y,
             int iterations) {
  std::vector<Eigen::MatrixXd> acts;
  auto loss = [&](const std::vector<double>& ww) {
    forward(s, ww.data(), in, acts);
    return (acts.back().row(0) - y).squaredNorm();
  };
  double mu = 1e-3, e = loss(w);
  const Eigen::Index np = static_cast<Eigen::Index>(w.size());
  std::vector<double> trial(w.size());
  for (int it = 0; it < iterations && mu < 1e10; ++it) {
    forward(s, w.data(), in, acts);
    const Eigen::VectorXd r = (acts.back().row(0) - y).transpose();
    const Eigen::MatrixXd J = jacobian(s, w.data(), acts);
    Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(np, np);
    jtj.selfadjointView<Eigen::Lower>().rankUpdate(J.transpose());
    const Eigen::VectorXd g = J.transpose() * r;
    while (mu < 1e10) {
      Eigen::MatrixXd h = jtj;
      h.diagonal().array() += mu;
      const Eigen::VectorXd step = h.selfadjointView<Eigen::Lower>().ldlt().solve(g);
      for (Eigen::Index k = 0; k < np; ++k) trial[k] = w[k] - step[k];
      const double et = loss(trial);
      if (et < e) {
        w.swap(trial);
        e = et;
        mu = std::max(mu * 0.1, 1e-12);
        break;
      }
      mu *= 10;
    }
  }
}

std::string cacheKey(const SigmoidParams& p, double i_max, const BpnnConfig& c) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "bpnn-v1;%.17g;%.17g;%.17g;%.17g;%.17g;%.17g;%.17g;%.17g;%d;%d;%d;%d;%u;%.17g;%.17g;%.17g;%d",
                p.a_s_per_mm, p.k_per_s, p.c0_ns_per_mm, p.b1_n_per_a, p.c1_n, p.b2_n_per_a, p.c2_n, i_max,
                c.hidden, c.hidden_layers, c.train_samples, c.validation_samples, c.seed, c.x_range_mm,
                c.v_range_mm_s, c.min_gain_n_per_a, c.iterations);
  return buf;
}

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : s) h = (h ^ ch) * 1099511628211ull;
  return h;
}

bool readDouble(std::istream& is, double& d) {
  std::string tok;
  if (!(is >> tok)) return false;
  char* end = nullptr;
  d = std::strtod(tok.c_str(), &end);
  return end == tok.c_str() + tok.size() && std::isfinite(d);
}

// Where |dF/dI| = |b1 S + b2| is small (u = x' + k x near the root of
// b1 tanh(a u/2) + b2 = 0, u = 0.31 mm/s for the seed's law) every current in
// [0, Imax] gives nearly the same force: the current is ill-determined by the
// force. With the default 20 N/A, one newton of force error (the seed's law
// fits its measurements no better) is already 0.05 A there, so points with a
// smaller gain (|u - 0.3| < about 2 mm/s) are out of the domain. With
// probability `focus`, u is drawn uniform over |a u / 2| < 3, where S
// switches sign and the inverse bends most: a few percent of the domain that
// uniform draws would leave too thinly sampled for the net to learn.
std::vector<BpnnSample> drawSamples(const SigmoidParams& p, double i_max_a, const BpnnConfig& cfg, int n,
                                    unsigned stream, double focus, double min_gain) {
  Stream rs(cfg.seed, stream);
  std::vector<BpnnSample> out;
  out.reserve(n);
  while (static_cast<int>(out.size()) < n) {
    const double x = rs.uniform(-cfg.x_range_mm, cfg.x_range_mm);
    double v = rs.uniform(-cfg.v_range_mm_s, cfg.v_range_mm_s);
    if (rs.uniform(0, 1) < focus) v = rs.uniform(-6, 6) / p.a_s_per_mm - p.k_per_s * x;
    if (std::abs(v) > cfg.v_range_mm_s || std::abs(gainAt(p, x, v)) < min_gain) continue;
    const double i = rs.uniform(0, i_max_a);
    out.push_back({x, v, sigmoidForce(p, i, x, v), i});
  }
  return out;
}
}  // namespace

std::vector<BpnnSample> bpnnSamples(const SigmoidParams& p, double i_max_a, const BpnnConfig& cfg, int n,
                                    unsigned stream) {
  return drawSamples(p, i_max_a, cfg, n, stream, 0.0, cfg.min_gain_n_per_a);
}

struct BpnnAccess {
  static bool load(BpnnInverse& net, const std::string& file, const std::string& key) {
    std::ifstream is(file);
    std::string line;
    if (!std::getline(is, line) || line != "mrknee-bpnn 1" || !std::getline(is, line) || line != key) return false;
    BpnnReport& r = net.report_;
    for (double* d : {&r.train_max_error_a, &r.train_rms_error_a, &r.validation_max_error_a, &r.validation_rms_error_a,
                      &r.train_max_error_normalized})
      if (!readDouble(is, *d)) return false;
    for (double& d : net.w_)
      if (!readDouble(is, d)) return false;
    std::string end;
    return (is >> end) && end == "end" && !(is >> end);
  }
  static bool save(const BpnnInverse& net, const std::string& file, const std::string& key) {
    static std::atomic<unsigned> counter{0};
    const std::string tmp = file + ".tmp." + std::to_string(getpid()) + "." + std::to_string(counter++);
    {
      std::ofstream os(tmp);
      const BpnnReport& r = net.report_;
      char buf[32];
      os << "mrknee-bpnn 1\n" << key << "\n";
      for (double d : {r.train_max_error_a, r.train_rms_error_a, r.validation_max_error_a, r.validation_rms_error_a,
                       r.train_max_error_normalized}) {
        std::snprintf(buf, sizeof buf, "%.17g", d);  // %.17g: the doubles come back bit for bit
        os << buf << "\n";
      }
      for (double d : net.w_) {
        std::snprintf(buf, sizeof buf, "%.17g", d);
        os << buf << "\n";
      }
      os << "end\n";
      if (!os.flush()) return false;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);  // atomic: readers see the old file or the whole new one
    if (ec) std::filesystem::remove(tmp, ec);
    return !ec;
  }
};

BpnnInverse BpnnInverse::trainOrLoad(const SigmoidParams& p, double i_max_a, const BpnnConfig& cfg,
                                     const std::string& cache_dir) {
  if (cfg.hidden < 1 || cfg.hidden > kMaxWidth || cfg.hidden_layers < 1 || cfg.hidden_layers > 2)
    throw std::invalid_argument("BpnnConfig: 1 or 2 hidden layers of 1 to 64 neurons");
  BpnnInverse net;
  net.sizes_ = layerSizes(cfg);
  net.w_.assign(paramCount(net.sizes_), 0.0);
  // Inputs and output normalised to about [-1, 1]; the force by its largest
  // magnitude on the domain (at a corner, at 0 A or Imax).
  double f_scale = 1e-9;
  for (double i : {0.0, i_max_a})
    for (double sx : {-1.0, 1.0})
      for (double sv : {-1.0, 1.0})
        f_scale = std::max(f_scale, std::abs(sigmoidForce(p, i, sx * cfg.x_range_mm, sv * cfg.v_range_mm_s)));
  net.scale_[0] = cfg.x_range_mm;
  net.scale_[1] = cfg.v_range_mm_s;
  net.scale_[2] = f_scale;
  net.scale_[3] = i_max_a;

  const std::string key = cacheKey(p, i_max_a, cfg);
  std::string file;
  if (!cache_dir.empty()) {
    char name[40];
    std::snprintf(name, sizeof name, "bpnn_%016llx.txt", static_cast<unsigned long long>(fnv1a(key)));
    std::error_code ec;
    std::filesystem::create_directories(cache_dir, ec);
    file = (std::filesystem::path(cache_dir) / name).string();
    if (BpnnAccess::load(net, file, key)) {
      net.report_.from_cache = true;
      net.report_.cache_file = file;
      return net;
    }
  }

  // Training reaches down to half the domain's gain: a net fits worst at the
  // edge of its data, and the domain's edge is where the inverse is steepest.
  const auto train = drawSamples(p, i_max_a, cfg, cfg.train_samples, 1, 0.5, 0.5 * cfg.min_gain_n_per_a);
  const auto valid = bpnnSamples(p, i_max_a, cfg, cfg.validation_samples, 2);
  Eigen::MatrixXd in(3, train.size());
  Eigen::RowVectorXd y(train.size());
  for (size_t k = 0; k < train.size(); ++k) {
    in.col(k) << train[k].x_mm / net.scale_[0], train[k].v_mm_s / net.scale_[1], train[k].force_n / f_scale;
    y[k] = 2 * train[k].current_a / i_max_a - 1;
  }
  Stream rs(cfg.seed, 3);
  size_t k = 0;
  for (size_t l = 1; l < net.sizes_.size(); ++l) {  // uniform in +-sqrt(3 / fan-in): unit-variance sums
    const double lim = std::sqrt(3.0 / net.sizes_[l - 1]);
    for (int j = 0; j < net.sizes_[l] * (net.sizes_[l - 1] + 1); ++j) net.w_[k++] = rs.uniform(-lim, lim);
  }
  trainLm(net.sizes_, net.w_, in, y, cfg.iterations);

  auto errors = [&](const std::vector<BpnnSample>& set, double& max_e, double& rms_e) {
    double sq = 0;
    max_e = 0;
    for (const auto& sm : set) {
      const double e = std::abs(net.rawCurrent(sm.force_n, sm.x_mm, sm.v_mm_s) - sm.current_a);
      max_e = std::max(max_e, e);
      sq += e * e;
    }
    rms_e = set.empty() ? 0 : std::sqrt(sq / set.size());
  };
  std::vector<BpnnSample> train_in_domain;
  for (const auto& sm : train)
    if (std::abs(gainAt(p, sm.x_mm, sm.v_mm_s)) >= cfg.min_gain_n_per_a) train_in_domain.push_back(sm);
  errors(train_in_domain, net.report_.train_max_error_a, net.report_.train_rms_error_a);
  errors(valid, net.report_.validation_max_error_a, net.report_.validation_rms_error_a);
  net.report_.train_max_error_normalized = net.report_.train_max_error_a / i_max_a;
  if (!file.empty() && BpnnAccess::save(net, file, key)) net.report_.cache_file = file;
  return net;
}

double BpnnInverse::rawCurrent(double force_n, double x_mm, double v_mm_s) const {
  // Plain loops on stack buffers: no allocation, called at the controller's rate.
  double buf[2][kMaxWidth] = {{x_mm / scale_[0], v_mm_s / scale_[1], force_n / scale_[2]}};
  const double* w = w_.data();
  for (size_t l = 1; l < sizes_.size(); ++l) {
    const double* in = buf[(l - 1) % 2];
    double* out = buf[l % 2];
    const int n_in = sizes_[l - 1], n_out = sizes_[l];
    for (int i = 0; i < n_out; ++i) {
      double z = w[n_out * n_in + i];
      for (int j = 0; j < n_in; ++j) z += w[i * n_in + j] * in[j];
      out[i] = l + 1 < sizes_.size() ? std::tanh(z) : z;
    }
    w += n_out * (n_in + 1);
  }
  return std::clamp(0.5 * (buf[(sizes_.size() - 1) % 2][0] + 1) * scale_[3], 0.0, scale_[3]);
}

InverseResult bpnnInverse(const BpnnInverse& net, const SigmoidParams& p, double force_n, double x_mm, double v_mm_s,
                          double i_max_a) {
  InverseResult r = sigmoidInverse(p, force_n, x_mm, v_mm_s, i_max_a);
  if (r.reachable) r.current_a = std::min(net.rawCurrent(force_n, x_mm, v_mm_s), i_max_a);
  return r;
}

std::string defaultBpnnCacheDir() {
  auto env = [](const char* n) {
    const char* v = std::getenv(n);
    return std::string(v ? v : "");
  };
  if (!env("MRKNEE_CACHE_DIR").empty()) return env("MRKNEE_CACHE_DIR");
  if (!env("XDG_CACHE_HOME").empty()) return env("XDG_CACHE_HOME") + "/mrknee";
  if (!env("HOME").empty()) return env("HOME") + "/.cache/mrknee";
  return "";
}

}  // namespace mrknee::actuators
