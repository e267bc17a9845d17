// Orientation prediction on quaternions. Sources: see predict.h (LaValle et al. 2014, "Head
// tracking for the Oculus Rift"; LaValle, "Virtual Reality", ch. 7.4; Kalata 1984).
#include <rlab/latency/predict.h>

namespace rlab::latency {

const char* predictor_name(PredictorKind kind) {
  switch (kind) {
    case PredictorKind::none: return "none";
    case PredictorKind::velocity: return "velocity";
    case PredictorKind::acceleration: return "acceleration";
    case PredictorKind::filter: return "filter";
  }
  return "none";
}

std::vector<PredictorKind> all_predictors() {
  return {PredictorKind::none, PredictorKind::velocity, PredictorKind::acceleration, PredictorKind::filter};
}

Expected<PredictorKind> parse_predictor(const std::string& text) {
  for (PredictorKind k : all_predictors())
    if (text == predictor_name(k)) return k;
  return make_error("--predict: '" + text + "' is not a predictor (expected none|velocity|acceleration|filter)");
}

DVec3 angular_velocity(const TimedOrientation& a, const TimedOrientation& b) {
  return rotation_vector(b.q * glm::conjugate(a.q)) / (b.t - a.t);
}

DQuat predict_constant_velocity(const TimedOrientation& a, const TimedOrientation& b, double horizon_s) {
  return glm::normalize(from_rotation_vector(angular_velocity(a, b) * horizon_s) * b.q);
}

DQuat predict_constant_acceleration(const TimedOrientation& a, const TimedOrientation& b,
                                    const TimedOrientation& c, double horizon_s) {
  // omega1 is the mean velocity over [a, b], i.e. the velocity at its midpoint under
  // constant acceleration; likewise omega2 over [b, c].
  const DVec3 w1 = angular_velocity(a, b), w2 = angular_velocity(b, c);
  const double mid1 = 0.5 * (a.t + b.t), mid2 = 0.5 * (b.t + c.t);
  const DVec3 accel = (w2 - w1) / (mid2 - mid1);
  const DVec3 w_at_c = w2 + accel * (c.t - mid2);
  return glm::normalize(from_rotation_vector(w_at_c * horizon_s + 0.5 * accel * horizon_s * horizon_s) * c.q);
}

void AlphaBetaFilter::update(const TimedOrientation& z) {
  if (count_++ == 0) {
    q_ = z.q;
    omega_ = DVec3(0.0);
    t_ = z.t;
    return;
  }
  const double dt = z.t - t_;
  t_ = z.t;
  if (dt <= 0) return;
  const DQuat predicted = glm::normalize(from_rotation_vector(omega_ * dt) * q_);
  const DVec3 r = rotation_vector(z.q * glm::conjugate(predicted));
  q_ = glm::normalize(from_rotation_vector(gains_.alpha * r) * predicted);
  omega_ += (gains_.beta / dt) * r;
}

DQuat AlphaBetaFilter::predict(double horizon_s) const {
  return glm::normalize(from_rotation_vector(omega_ * horizon_s) * q_);
}

void Predictor::push(const TimedOrientation& sample) {
  last_[0] = last_[1];
  last_[1] = last_[2];
  last_[2] = sample;
  ++count_;
  if (kind_ == PredictorKind::filter) filter_.update(sample);
}

DQuat Predictor::predict(double horizon_s) const {
  if (count_ == 0) return DQuat(1, 0, 0, 0);
  switch (kind_) {
    case PredictorKind::none: return last_[2].q;
    case PredictorKind::velocity:
      return count_ >= 2 ? predict_constant_velocity(last_[1], last_[2], horizon_s) : last_[2].q;
    case PredictorKind::acceleration:
      if (count_ >= 3) return predict_constant_acceleration(last_[0], last_[1], last_[2], horizon_s);
      return count_ >= 2 ? predict_constant_velocity(last_[1], last_[2], horizon_s) : last_[2].q;
    case PredictorKind::filter: return filter_.predict(horizon_s);
  }
  return last_[2].q;
}

}  // namespace rlab::latency
