// Depth-cycle graph and its strongly connected components (depth_cycles.h).
// Sources: lecture 8, "Depth Cycles"; Newell, Newell and Sancha 1972, "A solution to the
// hidden surface problem"; Tarjan 1972, "Depth-first search and linear graph algorithms".
#include <rlab/painter/depth_cycles.h>

#include <rlab/base/timing.h>

#include <algorithm>
#include <deque>
#include <unordered_map>

namespace rlab::painter {

namespace {

// Compressed adjacency: the "before" edges out of each node.
struct Graph {
  std::vector<uint32_t> offset;  // node count + 1
  std::vector<uint32_t> target;
};

Graph make_graph(size_t nodes, std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  Graph g;
  g.offset.assign(nodes + 1, 0);
  for (auto& e : edges) g.offset[e.first + 1]++;
  for (size_t i = 0; i < nodes; ++i) g.offset[i + 1] += g.offset[i];
  g.target.resize(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) g.target[i] = edges[i].second;  // sorted by source
  return g;
}

// Tarjan's SCC algorithm with an explicit call stack. Returns the component of each node.
std::vector<uint32_t> strongly_connected(const Graph& g, uint32_t& component_count) {
  const uint32_t n = uint32_t(g.offset.size() - 1);
  constexpr uint32_t kUnvisited = 0xFFFFFFFFu;
  std::vector<uint32_t> index(n, kUnvisited), low(n, 0), component(n, kUnvisited);
  std::vector<uint32_t> stack;
  std::vector<bool> on_stack(n, false);
  struct Frame {
    uint32_t node, next_edge;
  };
  std::vector<Frame> calls;
  uint32_t counter = 0;
  component_count = 0;
  for (uint32_t root = 0; root < n; ++root) {
    if (index[root] != kUnvisited) continue;
    calls.push_back({root, g.offset[root]});
    index[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!calls.empty()) {
      Frame& f = calls.back();
      if (f.next_edge < g.offset[f.node + 1]) {
        uint32_t w = g.target[f.next_edge++];
        if (index[w] == kUnvisited) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = true;
          calls.push_back({w, g.offset[w]});
        } else if (on_stack[w]) {
          low[f.node] = std::min(low[f.node], index[w]);
        }
        continue;
      }
      // All edges done: pop the node; a root of a component pops the component.
      uint32_t v = f.node;
      calls.pop_back();
      if (!calls.empty()) low[calls.back().node] = std::min(low[calls.back().node], low[v]);
      if (low[v] == index[v]) {
        uint32_t w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          component[w] = component_count;
        } while (w != v);
        component_count++;
      }
    }
  }
  return component;
}

// A shortest closed path from start back to start inside its component (BFS).
std::vector<uint32_t> witness_cycle(const Graph& g, const std::vector<uint32_t>& component,
                                    uint32_t start) {
  std::unordered_map<uint32_t, uint32_t> parent;
  std::deque<uint32_t> queue{start};
  parent[start] = start;
  while (!queue.empty()) {
    uint32_t v = queue.front();
    queue.pop_front();
    for (uint32_t e = g.offset[v]; e < g.offset[v + 1]; ++e) {
      uint32_t w = g.target[e];
      if (component[w] != component[start]) continue;
      if (w == start) {
        std::vector<uint32_t> path;
        for (uint32_t u = v; u != start; u = parent[u]) path.push_back(u);
        path.push_back(start);
        std::reverse(path.begin(), path.end());
        return path;
      }
      if (parent.emplace(w, v).second) queue.push_back(w);
    }
  }
  return {start};
}

}  // namespace

CycleReport find_depth_cycles(const raster::ScreenGeometry& geometry, int threads) {
  auto t0 = Clock::now();
  CycleReport report;
  std::vector<ProjectedTriangle> tris(geometry.triangles.size());
  for (size_t i = 0; i < tris.size(); ++i) tris[i] = projected(geometry.triangles[i]);
  std::vector<OverlapPair> pairs = overlapping_pairs(tris, geometry.width, geometry.height, threads);

  // Nodes: the scene ids present, numbered densely in ascending order.
  std::vector<uint32_t> ids;
  ids.reserve(geometry.triangles.size());
  for (const raster::ScreenTriangle& t : geometry.triangles) ids.push_back(t.id);
  std::vector<uint32_t> node_id = ids;
  std::sort(node_id.begin(), node_id.end());
  node_id.erase(std::unique(node_id.begin(), node_id.end()), node_id.end());
  auto node_of = [&](uint32_t screen) {
    return uint32_t(std::lower_bound(node_id.begin(), node_id.end(), ids[screen]) - node_id.begin());
  };

  std::vector<std::pair<uint32_t, uint32_t>> edges, crossing;
  for (const OverlapPair& p : pairs) {
    uint32_t a = node_of(p.a), b = node_of(p.b);
    if (a == b) continue;
    report.overlapping_pairs++;
    if (p.relation == Overlap::a_behind_b) edges.push_back({a, b});
    else if (p.relation == Overlap::b_behind_a) edges.push_back({b, a});
    else {
      edges.push_back({a, b});
      edges.push_back({b, a});
      crossing.push_back({std::min(node_id[a], node_id[b]), std::max(node_id[a], node_id[b])});
    }
  }
  std::sort(crossing.begin(), crossing.end());
  crossing.erase(std::unique(crossing.begin(), crossing.end()), crossing.end());
  report.interpenetrating = std::move(crossing);

  Graph g = make_graph(node_id.size(), edges);
  report.graph_edges = g.target.size();
  uint32_t components = 0;
  std::vector<uint32_t> component = strongly_connected(g, components);
  std::vector<std::vector<uint32_t>> members(components);
  for (uint32_t v = 0; v < uint32_t(component.size()); ++v) members[component[v]].push_back(v);
  for (auto& m : members) {
    if (m.size() < 2) continue;
    DepthCycle c;
    for (uint32_t v : m) c.triangles.push_back(node_id[v]);  // ascending: nodes are ascending ids
    for (uint32_t v : witness_cycle(g, component, m.front())) c.cycle.push_back(node_id[v]);
    report.triangles_in_cycles += c.triangles.size();
    report.cycles.push_back(std::move(c));
  }
  std::sort(report.cycles.begin(), report.cycles.end(),
            [](const DepthCycle& a, const DepthCycle& b) { return a.triangles[0] < b.triangles[0]; });
  report.ms = ms_since(t0);
  return report;
}

DepthImage cycle_mask(const raster::ScreenGeometry& geometry, const CycleReport& report,
                      const RenderSettings& settings) {
  std::unordered_map<uint32_t, uint32_t> cycle_of;
  for (size_t c = 0; c < report.cycles.size(); ++c)
    for (uint32_t id : report.cycles[c].triangles) cycle_of[id] = uint32_t(c);
  DepthImage mask(geometry.width, geometry.height, 0.0f);
  if (cycle_of.empty()) return mask;
  std::vector<uint32_t> order;
  for (uint32_t i = 0; i < uint32_t(geometry.triangles.size()); ++i)
    if (cycle_of.count(geometry.triangles[i].id)) order.push_back(i);
  raster::RasterOptions options;
  options.threads = settings.threads;
  options.order = &order;
  Frame f;
  raster::rasterize(geometry, options, f);
  for (size_t i = 0; i < mask.pixels.size(); ++i)
    if (f.ids.pixels[i] != kBackgroundId) mask.pixels[i] = float(cycle_of[f.ids.pixels[i]] + 1);
  return mask;
}

void add_cycle_report(const raster::ScreenGeometry& geometry, const CycleReport& report,
                      const RenderSettings& settings, Frame& frame) {
  frame.extra["cycles"] = double(report.cycles.size());
  frame.extra["cycle_triangles"] = double(report.triangles_in_cycles);
  frame.extra["interpenetrating_pairs"] = double(report.interpenetrating.size());
  frame.extra["overlapping_pairs"] = double(report.overlapping_pairs);
  frame.extra["cycles_ms"] = report.ms;
  frame.maps["cycles"] = cycle_mask(geometry, report, settings);
}

}  // namespace rlab::painter
