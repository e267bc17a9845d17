// Predicting the head's orientation at a horizon (the expected photon time) from tracker
// samples, on quaternions: none (the last sample), constant angular velocity, constant
// angular acceleration, and an alpha-beta filter on orientation and angular velocity.
//
// Sources: the lecture slides "Improving Latency and Frame Rates" (prediction);
// LaValle, "Virtual Reality", ch. 7.4 (prediction of the head pose) and ch. 9.1;
// LaValle, Yershova, Katsev, Antonov, "Head tracking for the Oculus Rift", ICRA 2014
// (constant-velocity and constant-acceleration prediction of the orientation, 20 ms
// horizons); Kalata, "The tracking index: a generalized parameter for alpha-beta and
// alpha-beta-gamma target trackers", IEEE Trans. AES 20(2), 1984 (the alpha-beta filter;
// beta = alpha^2 / (2 - alpha) is Benedict and Bordner's choice).
//
// Numeric contract: angular velocities are world-frame rotation vectors per second,
// estimated from the log of the relative rotation of two samples: omega =
// log(q_k q_{k-1}^-1) / (t_k - t_{k-1}) (rotation.h); prediction is q(t_k + h) =
// exp(omega h) q_k. For a rotation about a fixed axis at a constant rate this is exact at
// any horizon; with the acceleration term (omega h + alpha h^2 / 2) it is exact for a
// fixed axis and constant angular acceleration. Samples must come in increasing time.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/latency/rotation.h>

#include <string>
#include <vector>

namespace rlab::latency {

enum class PredictorKind { none, velocity, acceleration, filter };

const char* predictor_name(PredictorKind kind);  // "none", "velocity", "acceleration", "filter"
Expected<PredictorKind> parse_predictor(const std::string& text);
std::vector<PredictorKind> all_predictors();

struct TimedOrientation {
  double t = 0;  // seconds
  DQuat q{1, 0, 0, 0};
};

// The pure formulas, on the last two or three samples (a before b before c).
DVec3 angular_velocity(const TimedOrientation& a, const TimedOrientation& b);  // rad/s, at (a.t + b.t) / 2
DQuat predict_constant_velocity(const TimedOrientation& a, const TimedOrientation& b, double horizon_s);
DQuat predict_constant_acceleration(const TimedOrientation& a, const TimedOrientation& b,
                                    const TimedOrientation& c, double horizon_s);

// Alpha-beta filter gains per sample. Defaults: alpha 0.3 and Benedict-Bordner's beta =
// alpha^2 / (2 - alpha) = 0.053. At 1000 Hz they follow the built-in traces' turns (the
// filter lags a little behind constant velocity without noise) and damp tracker noise
// (at 0.02 deg of noise the filter's error is a third of constant velocity's; docs/latency.md).
struct FilterGains {
  double alpha = 0.3;                 // share of the orientation residual taken each sample
  double beta = 0.09 / 1.7;           // share of the residual / dt added to the angular velocity
};

// The alpha-beta filter: state (q, omega). Per sample z at time t, with dt since the last:
//   predicted  q- = exp(omega dt) q
//   residual   r  = log(z q-^-1)                   (world-frame rotation vector)
//   update     q  = exp(alpha r) q-,  omega += beta r / dt
// The first sample sets q = z, omega = 0. predict(h) = exp(omega h) q.
class AlphaBetaFilter {
 public:
  explicit AlphaBetaFilter(FilterGains gains = {}) : gains_(gains) {}
  void update(const TimedOrientation& z);
  DQuat predict(double horizon_s) const;
  bool empty() const { return count_ == 0; }
  DVec3 angular_velocity() const { return omega_; }

 private:
  FilterGains gains_;
  DQuat q_{1, 0, 0, 0};
  DVec3 omega_{0.0};
  double t_ = 0;
  long count_ = 0;
};

// A streaming predictor: feed the tracker samples in order, ask for the orientation
// horizon_s after the last one. With too few samples for its model it falls back to the
// model it can fit (acceleration -> velocity -> the last sample).
class Predictor {
 public:
  explicit Predictor(PredictorKind kind, FilterGains gains = {}) : kind_(kind), filter_(gains) {}
  void push(const TimedOrientation& sample);
  DQuat predict(double horizon_s) const;
  PredictorKind kind() const { return kind_; }
  long samples_seen() const { return count_; }

 private:
  PredictorKind kind_;
  AlphaBetaFilter filter_;
  TimedOrientation last_[3];  // last_[2] the newest
  long count_ = 0;
};

}  // namespace rlab::latency
