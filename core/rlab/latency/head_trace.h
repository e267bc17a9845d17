// Head motion for the latency model: a trace is the head's orientation (and, when known,
// position) as a function of time. Built-in traces are analytic, so the true pose at any
// instant (photon time included) is exact; a recorded trace (CSV) is interpolated with
// slerp between its samples.
//
// Sources: the lecture slides "Improving Latency and Frame Rates"; LaValle, "Virtual
// Reality", ch. 7.4 "Improving Latency and Frame Rates" (head motion rates: a comfortable
// pan, quick turns of several hundred degrees per second); ch. 9.1 (orientation tracking).
//
// Numeric contract: times in seconds (double), orientations as unit glm::dquat mapping head
// coordinates to world coordinates, the head looking down its -Z with +Y up. Each built-in
// is yaw about world +Y followed by pitch about the head's +X: q = R_y(yaw) R_x(pitch); yaw
// and pitch are smooth closed-form functions of t, defined for every t (the built-ins have
// no end; a CSV trace holds its first/last pose outside its time range).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/latency/rotation.h>

#include <functional>
#include <string>
#include <vector>

namespace rlab::latency {

struct HeadSample {
  double t = 0;                    // seconds
  DQuat orientation{1, 0, 0, 0};   // unit
  bool has_position = false;
  DVec3 position{0.0};             // metres, world frame (the CSV's px,py,pz)
};

struct HeadTrace {
  std::string name;                                   // built-in name or the CSV's path
  std::function<HeadSample(double)> analytic;         // built-ins: the pose at any t
  std::vector<HeadSample> samples;                    // CSV: strictly increasing t
  double start_s = 0;                                 // first sample (0 for built-ins)
  double end_s = 0;                                   // last sample; built-ins: +infinity

  // The pose at time t: exact for analytic traces, slerp (orientation) and linear
  // (position) between the two samples around t otherwise, clamped at the ends.
  HeadSample at(double t) const;
  DQuat orientation(double t) const { return at(t).orientation; }
  bool has_positions() const;
};

// "slow-pan", "fast-yaw", "quick-turns", "nod".
std::vector<std::string> builtin_trace_names();
// One line describing each built-in (for --help and the app).
std::string builtin_trace_description(const std::string& name);
Expected<HeadTrace> builtin_trace(const std::string& name);

// A trace at a constant yaw rate (deg/s) about world +Y, and one at a constant yaw
// acceleration (yaw = rate t + accel t^2 / 2): the analytic cases of the predictors' tests.
HeadTrace constant_yaw_rate_trace(double rate_deg_s);
HeadTrace constant_yaw_acceleration_trace(double rate_deg_s, double accel_deg_s2);

// The CSV form: one sample a line, "t,w,x,y,z" or "t,w,x,y,z,px,py,pz" (seconds, a unit
// quaternion, metres); an optional header line (the first line, every field a name);
// '#' starts a comment (to the end of the line); blank lines skipped. Errors name the
// label, the line and the problem, one line: "head.csv: line 7: column 3 'abc' is not a
// number". A quaternion within 1e-3 of unit length is normalised, otherwise refused.
// Times are at most kMaxTraceTime in magnitude: Unix time in seconds fits, and the latency
// model's tick arithmetic (t0 + m P, a render's end t + R for R >= 1 us) keeps sub-
// microsecond resolution there; a microsecond timestamp (1.7e15) would make t + R == t and
// the model never reach the trace's end (a hang, found while fuzz_trace was written). Positions are at most
// kMaxTracePosition metres (Earth-centred coordinates fit), so that differences and slerp's
// interpolation between samples stay finite (+-1.7e308 interpolated to inf, time gaps of 3e308 to NaN).
// A field quoted in an error shows control bytes as '?' and at most 40 of its bytes.
// The samples' times are returned relative to the first sample (start_s = 0): the model's
// sums keep full precision, so a log in Unix seconds simulates as the same log from 0.
inline constexpr double kMaxTraceTime = 1e10;     // seconds (about 317 years)
inline constexpr double kMaxTracePosition = 1e7;  // metres
Expected<HeadTrace> parse_trace_csv(const std::string& text, const std::string& label);
Expected<HeadTrace> load_trace_csv(const std::string& path);
// A built-in name, or a path ending in .csv.
Expected<HeadTrace> load_trace(const std::string& name_or_path);

// The trace sampled at rate_hz from its start for duration_s, as CSV text (with a header;
// positions when the trace has them), to be read back by parse_trace_csv.
std::string trace_to_csv(const HeadTrace& trace, double rate_hz, double duration_s);
// One row of that CSV, its newline included: t,w,x,y,z[,px,py,pz] (the pose of s at time t),
// each number as "%.17g" (a double reads back to the same bits).
std::string trace_csv_row(double t, const HeadSample& s, bool positions);

}  // namespace rlab::latency
