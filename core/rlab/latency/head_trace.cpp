// Built-in head traces (closed form), slerp between recorded samples, and the CSV reader.
// Sources: see head_trace.h (LaValle, "Virtual Reality", ch. 7.4; the lecture's slides).
#include <rlab/latency/head_trace.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace rlab::latency {

namespace {

DQuat yaw_pitch(double yaw_deg, double pitch_deg) {
  const DQuat yaw = glm::angleAxis(radians(yaw_deg), DVec3(0, 1, 0));
  const DQuat pitch = glm::angleAxis(radians(pitch_deg), DVec3(1, 0, 0));
  return yaw * pitch;
}

HeadSample pose(double t, double yaw_deg, double pitch_deg) {
  HeadSample s;
  s.t = t;
  s.orientation = yaw_pitch(yaw_deg, pitch_deg);
  return s;
}

double sine(double amplitude, double hz, double t) { return amplitude * std::sin(2.0 * kPiD * hz * t); }

// One quick turn of `angle` degrees in T seconds: the speed rises as a half cosine over
// the first 85% of the turn and falls as a half cosine over the last 15% (an abrupt stop:
// 60 ms from full speed to rest for the built-in's 0.4 s turn). Peak speed 2 angle / T.
// Returns the angle turned after time u in [0, T]; position and speed are continuous.
double quick_turn(double angle, double T, double u) {
  const double Ta = 0.85 * T, Tf = T - Ta, v = 2.0 * angle / T;
  if (u <= 0) return 0;
  if (u >= T) return angle;
  if (u <= Ta) return 0.5 * v * (u - Ta / kPiD * std::sin(kPiD * u / Ta));
  const double tau = u - Ta;
  return 0.5 * v * Ta + 0.5 * v * (tau + Tf / kPiD * std::sin(kPiD * tau / Tf));
}

// quick-turns: a 1.6 s cycle: turn +50 deg in 0.4 s, hold 0.4 s, turn back, hold.
// Peak 250 deg/s; the stops at t = 0.4, 1.2 s (mod 1.6).
double quick_turns_yaw(double t) {
  const double period = 1.6, T = 0.4, hold = 0.4, angle = 50.0;
  const double u = t - period * std::floor(t / period);
  if (u < T + hold) return quick_turn(angle, T, u);
  return angle - quick_turn(angle, T, u - (T + hold));
}

struct Builtin {
  const char* name;
  const char* description;
  std::function<HeadSample(double)> pose;
};

const std::vector<Builtin>& builtins() {
  static const std::vector<Builtin> kBuiltins = {
      {"slow-pan", "a steady pan: yaw 20 deg/s, pitch drifting +-3 deg at 0.25 Hz",
       [](double t) { return pose(t, 20.0 * t, sine(3.0, 0.25, t)); }},
      {"fast-yaw", "yaw sweeps 40 deg at 0.9 Hz plus 8 deg at 1.9 Hz (100 to 300 deg/s through the middle)",
       [](double t) { return pose(t, sine(40.0, 0.9, t) + sine(8.0, 1.9, t), sine(4.0, 0.45, t)); }},
      {"quick-turns", "turns of 50 deg in 0.4 s (peak 250 deg/s) ending in an abrupt 60 ms stop, then 0.4 s still",
       [](double t) { return pose(t, quick_turns_yaw(t), 0.0); }},
      {"nod", "nodding: pitch +-15 deg at 1.5 Hz (peak 141 deg/s), yaw +-5 deg at 0.3 Hz",
       [](double t) { return pose(t, sine(5.0, 0.3, t), sine(15.0, 1.5, t)); }},
  };
  return kBuiltins;
}

HeadTrace analytic_trace(std::string name, std::function<HeadSample(double)> f) {
  HeadTrace trace;
  trace.name = std::move(name);
  trace.analytic = std::move(f);
  trace.start_s = 0;
  trace.end_s = std::numeric_limits<double>::infinity();
  return trace;
}

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return s.substr(a, b - a);
}

bool parse_double(const std::string& text, double* out) {
  if (text.empty()) return false;
  const char* begin = text.data();
  if (*begin == '+') ++begin;  // from_chars refuses a leading '+'
  auto [end, ec] = std::from_chars(begin, text.data() + text.size(), *out);
  return ec == std::errc() && end == text.data() + text.size();
}

// A field as an error shows it: control bytes as '?' (a field can hold any byte but '\n'
// and ',': fuzz_trace found a DEL in one), at most 40 bytes of it (a number may have
// thousands of digits), so the message stays one short printable line.
std::string shown(const std::string& field) {
  std::string q = field.size() > 40 ? field.substr(0, 40) + "..." : field;
  for (char& c : q)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return q;
}
std::string quoted(const std::string& field) {  // (appended: GCC 12 warns falsely (-Wrestrict) on "'" + a temporary)
  std::string q = "'";
  q += shown(field);
  return q += "'";
}

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

}  // namespace

HeadSample HeadTrace::at(double t) const {
  if (analytic) return analytic(t);
  if (samples.empty()) return HeadSample{t};
  if (t <= samples.front().t) return HeadSample{t, samples.front().orientation, samples.front().has_position, samples.front().position};
  if (t >= samples.back().t) return HeadSample{t, samples.back().orientation, samples.back().has_position, samples.back().position};
  // The first sample after t.
  auto it = std::upper_bound(samples.begin(), samples.end(), t, [](double x, const HeadSample& s) { return x < s.t; });
  const HeadSample& b = *it;
  const HeadSample& a = *(it - 1);
  const double s = (t - a.t) / (b.t - a.t);
  HeadSample out;
  out.t = t;
  out.orientation = slerp_shortest(a.orientation, b.orientation, s);
  out.has_position = a.has_position;
  out.position = a.position + (b.position - a.position) * s;
  return out;
}

bool HeadTrace::has_positions() const { return !analytic && !samples.empty() && samples.front().has_position; }

std::vector<std::string> builtin_trace_names() {
  std::vector<std::string> names;
  for (const Builtin& b : builtins()) names.push_back(b.name);
  return names;
}

std::string builtin_trace_description(const std::string& name) {
  for (const Builtin& b : builtins())
    if (name == b.name) return b.description;
  return "";
}

Expected<HeadTrace> builtin_trace(const std::string& name) {
  for (const Builtin& b : builtins())
    if (name == b.name) return analytic_trace(b.name, b.pose);
  std::string names;
  for (const Builtin& b : builtins()) {
    if (!names.empty()) names += '|';
    names += b.name;
  }
  return make_error("--trace: no built-in trace '" + name + "' (expected " + names + " or a .csv file)");
}

HeadTrace constant_yaw_rate_trace(double rate_deg_s) {
  return analytic_trace("constant-yaw-rate", [=](double t) { return pose(t, rate_deg_s * t, 0.0); });
}

HeadTrace constant_yaw_acceleration_trace(double rate_deg_s, double accel_deg_s2) {
  return analytic_trace("constant-yaw-acceleration",
                        [=](double t) { return pose(t, rate_deg_s * t + 0.5 * accel_deg_s2 * t * t, 0.0); });
}

Expected<HeadTrace> parse_trace_csv(const std::string& text, const std::string& label) {
  HeadTrace trace;
  trace.name = label;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  bool seen_first = false;  // the first non-blank, non-comment line (a header may stand there)
  while (std::getline(in, raw)) {
    ++line_no;
    std::string line = raw.substr(0, raw.find('#'));
    line = trim(line);
    if (line.empty()) continue;
    const std::string where = label + ": line " + std::to_string(line_no) + ": ";
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(trim(f));
    if (line.back() == ',') fields.push_back("");
    const bool first = !seen_first;
    seen_first = true;
    double value = 0;
    if (first) {  // a header: every field a name, none a number
      bool names = true;
      for (const std::string& field : fields) names = names && !field.empty() && !parse_double(field, &value);
      if (names) continue;
    }
    if (fields.size() != 5 && fields.size() != 8)
      return make_error(where + std::to_string(fields.size()) + " columns, expected 5 (t,w,x,y,z) or 8 (t,w,x,y,z,px,py,pz)");
    double v[8];
    for (size_t i = 0; i < fields.size(); ++i) {
      if (!parse_double(fields[i], &v[i]))
        return make_error(where + "column " + std::to_string(i + 1) + " " + quoted(fields[i]) + " is not a number");
      if (!std::isfinite(v[i]))
        return make_error(where + "column " + std::to_string(i + 1) + " " + quoted(fields[i]) + " is not finite");
    }
    if (std::abs(v[0]) > kMaxTraceTime)
      return make_error(where + "time " + shown(fields[0]) + " s is beyond 1e10 s (times are seconds: a ms, us or ns "
                        "timestamp needs converting)");
    for (size_t i = 5; i < fields.size(); ++i)
      if (std::abs(v[i]) > kMaxTracePosition)
        return make_error(where + "column " + std::to_string(i + 1) + " position " + shown(fields[i]) +
                          " m is beyond 1e7 m");
    if (!trace.samples.empty() && !(v[0] > trace.samples.back().t))
      return make_error(where + "time " + shown(fields[0]) + " s is not after the previous sample's " + fmt(trace.samples.back().t) + " s");
    if (!trace.samples.empty() && (fields.size() == 8) != trace.samples.front().has_position)
      return make_error(where + std::to_string(fields.size()) + " columns, but the first sample has " +
                        (trace.samples.front().has_position ? "8" : "5"));
    DQuat q(v[1], v[2], v[3], v[4]);
    const double norm = std::sqrt(glm::dot(q, q));
    if (norm == 0) return make_error(where + "the quaternion (w,x,y,z) is zero, not a rotation");
    if (std::abs(norm - 1.0) > 1e-3)
      return make_error(where + "the quaternion (w,x,y,z) has length " + fmt(norm) + ", not 1 (within 1e-3)");
    HeadSample s;
    s.t = v[0];
    s.orientation = q / norm;
    if (fields.size() == 8) {
      s.has_position = true;
      s.position = DVec3(v[5], v[6], v[7]);
    }
    trace.samples.push_back(s);
  }
  if (trace.samples.size() < 2)
    return make_error(label + ": " + std::to_string(trace.samples.size()) + " sample(s), a trace needs at least 2");
  // Times relative to the first sample: a tracker log in Unix seconds (1.7e9) leaves a double
  // 2.4e-7 s of resolution, and the model's sums of sample, render and refresh times then
  // drift (3.997 ms mean latency instead of 3.5 at 1000 Hz). The differences are exact to that
  // resolution; the trace and every record then start at 0.
  const double t0 = trace.samples.front().t;
  for (HeadSample& sample : trace.samples) sample.t -= t0;
  trace.start_s = 0;
  trace.end_s = trace.samples.back().t;
  return trace;
}

Expected<HeadTrace> load_trace_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path + ": cannot open the trace file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_trace_csv(ss.str(), path);
}

Expected<HeadTrace> load_trace(const std::string& name_or_path) {
  const std::string& s = name_or_path;
  if (s.size() > 4 && s.compare(s.size() - 4, 4, ".csv") == 0) return load_trace_csv(s);
  return builtin_trace(s);
}

std::string trace_csv_row(double t, const HeadSample& s, bool positions) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g", t, s.orientation.w, s.orientation.x, s.orientation.y,
                s.orientation.z);
  std::string row = buf;
  if (positions) {
    std::snprintf(buf, sizeof buf, ",%.17g,%.17g,%.17g", s.position.x, s.position.y, s.position.z);
    row += buf;
  }
  return row + "\n";
}

std::string trace_to_csv(const HeadTrace& trace, double rate_hz, double duration_s) {
  const bool positions = trace.has_positions();
  std::string out = positions ? "t,w,x,y,z,px,py,pz\n" : "t,w,x,y,z\n";
  out += "# " + trace.name + " sampled at " + fmt(rate_hz) + " Hz\n";
  const long n = long(std::floor(duration_s * rate_hz + 1e-9));
  for (long k = 0; k <= n; ++k) {
    const double t = trace.start_s + double(k) / rate_hz;
    if (t > trace.end_s) break;
    out += trace_csv_row(t, trace.at(t), positions);
  }
  return out;
}

}  // namespace rlab::latency
