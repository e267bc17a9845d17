// Fuzz target: a recorded head trace as `renderlab latency --trace FILE.csv` and the app's
// latency panel read it (core/rlab/latency/head_trace.cpp, parse_trace_csv). The contract
// of head_trace.h: either a trace of at least 2 samples, strictly increasing finite times,
// unit finite quaternions, finite positions on every sample or on none, whose slerp between
// samples (HeadTrace::at) is a unit finite pose and which reads back from its own CSV to the
// same samples, and which the latency model simulates (0.05 s of it, with prediction: no
// hang, finite latencies and errors, or one line naming the file); or one printable line starting with the file's name ("head.csv: line N: ...",
// N a line of the file).
#include <rlab/latency/head_trace.h>
#include <rlab/latency/pipeline.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

using rlab::latency::DQuat;
using rlab::latency::DVec3;
using rlab::latency::HeadSample;

bool finite(const DVec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool unit(const DQuat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) &&
         std::abs(std::sqrt(glm::dot(q, q)) - 1.0) < 1e-9;
}
// The same rotation (q and -q are one rotation).
bool same_rotation(const DQuat& a, const DQuat& b, double tol) { return std::abs(std::abs(glm::dot(a, b)) - 1.0) < tol; }

void check_pose(const HeadSample& s, bool positions) {
  if (!unit(s.orientation)) std::abort();
  if (s.has_position != positions) std::abort();
  if (positions && !finite(s.position)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string name = "head.csv";
  const std::string text(reinterpret_cast<const char*>(data), size);
  rlab::Expected<rlab::latency::HeadTrace> trace = rlab::latency::parse_trace_csv(text, name);
  if (!trace) {
    const std::string& e = trace.error();
    if (e.rfind(name + ": ", 0) != 0) std::abort();
    for (char c : e)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) std::abort();  // one printable line
    if (e.size() > 400) std::abort();  // a line, not the file quoted back
    // "head.csv: line N: ...": N is a line of the file (1-based, '\n'-separated).
    const std::string prefix = name + ": line ";
    if (e.rfind(prefix, 0) == 0) {
      const long n = std::strtol(e.c_str() + prefix.size(), nullptr, 10);
      long lines = 1;
      for (char c : text) lines += c == '\n';
      if (n < 1 || n > lines) std::abort();
    }
    return 0;
  }
  const rlab::latency::HeadTrace& t = *trace;
  if (t.name != name || t.analytic || t.samples.size() < 2) std::abort();
  const bool positions = t.samples.front().has_position;
  if (t.has_positions() != positions) std::abort();
  if (t.start_s != t.samples.front().t || t.end_s != t.samples.back().t) std::abort();
  for (size_t i = 0; i < t.samples.size(); ++i) {
    const HeadSample& s = t.samples[i];
    if (!std::isfinite(s.t) || (i > 0 && !(s.t > t.samples[i - 1].t))) std::abort();
    check_pose(s, positions);
  }

  // HeadTrace::at: the samples themselves at their times, unit finite poses between them
  // (a quarter, half and three quarters of the way), the end samples held outside.
  for (size_t i = 0; i < t.samples.size(); ++i) {
    const HeadSample& s = t.samples[i];
    const HeadSample at = t.at(s.t);
    check_pose(at, positions);
    if (!same_rotation(at.orientation, s.orientation, 1e-12)) std::abort();
    if (i + 1 == t.samples.size()) break;
    const double a = s.t, b = t.samples[i + 1].t;
    for (double f : {0.25, 0.5, 0.75}) {
      const double x = a * (1.0 - f) + b * f;  // no overflow for finite a, b
      if (!(x >= a && x <= b)) continue;
      check_pose(t.at(x), positions);
    }
  }
  const double before = t.start_s - 1.0, after = t.end_s + 1.0;
  if (before < t.start_s && !same_rotation(t.at(before).orientation, t.samples.front().orientation, 1e-12)) std::abort();
  if (after > t.end_s && !same_rotation(t.at(after).orientation, t.samples.back().orientation, 1e-12)) std::abort();

  // The samples written back as CSV (shortest exact doubles) read to the same trace.
  std::string csv = positions ? "t,w,x,y,z,px,py,pz\n" : "t,w,x,y,z\n";
  for (const HeadSample& s : t.samples) csv += rlab::latency::trace_csv_row(s.t, s, positions);
  rlab::Expected<rlab::latency::HeadTrace> again = rlab::latency::parse_trace_csv(csv, name);
  if (!again || again->samples.size() != t.samples.size()) std::abort();
  for (size_t i = 0; i < t.samples.size(); ++i) {
    const HeadSample &s = t.samples[i], &r = again->samples[i];
    if (r.t != s.t || r.has_position != s.has_position || r.position != s.position) std::abort();
    if (!same_rotation(r.orientation, s.orientation, 1e-14)) std::abort();
  }

  // The model over the trace's first 50 ms, as `renderlab latency --trace FILE` runs it.
  rlab::latency::LatencySettings settings;
  settings.duration_s = 0.05;
  settings.prediction.predictor = rlab::latency::PredictorKind::velocity;
  rlab::Expected<rlab::latency::LatencyResult> result = rlab::latency::simulate(t, settings);
  if (!result) {
    if (result.error().rfind(name + ": ", 0) != 0 || result.error().find('\n') != std::string::npos) std::abort();
    return 0;
  }
  for (const rlab::latency::FrameRecord& f : result->frames)
    if (!std::isfinite(f.latency_ms) || !(f.latency_ms >= 0) || !std::isfinite(f.error_deg) || !unit(f.shown))
      std::abort();
  return 0;
}
