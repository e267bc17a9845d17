// The Newell-Newell-Sancha depth-sort algorithm with splitting (newell.h).
// Sources: Newell, Newell and Sancha 1972, "A solution to the hidden surface problem",
// Proc. ACM National Conference; Foley, van Dam, Feiner and Hughes, Computer Graphics:
// Principles and Practice, 2nd ed., sec. 15.5.1 "The depth-sort algorithm".
#include <rlab/painter/newell.h>

#include <rlab/base/timing.h>
#include <rlab/painter/depth_order.h>
#include <rlab/painter/pieces.h>

#include <algorithm>
#include <deque>
#include <set>

namespace rlab::painter {

namespace {

struct Item {
  Piece piece;
  Plane plane;          // of the source triangle (pieces share it)
  int eye_side = 0;     // sign of the eye's distance to the plane; 0 on it (edge-on)
  double w_min = 0, w_max = 0;  // eye depth extent
  ProjectedTriangle proj;
  bool alive = true;
  bool moved = false;
};

struct Context {
  glm::dmat4 view_projection;
  glm::dvec3 eye;
  double width, height, eps;
};

Item make_item(const Context& ctx, const Piece& piece, const Plane& plane) {
  Item it;
  it.piece = piece;
  it.plane = plane;
  double se = plane.n == glm::dvec3(0.0) ? 0.0 : plane.distance(Vec3(ctx.eye));
  it.eye_side = se > ctx.eps ? 1 : se < -ctx.eps ? -1 : 0;
  it.w_min = 1e300;
  it.w_max = -1e300;
  for (int i = 0; i < 3; ++i) {
    glm::dvec4 c = ctx.view_projection * glm::dvec4(glm::dvec3(piece.p[i]), 1.0);
    it.w_min = std::min(it.w_min, c.w);
    it.w_max = std::max(it.w_max, c.w);
    it.proj.x[i] = (c.x / c.w + 1.0) * 0.5 * ctx.width;
    it.proj.y[i] = (1.0 - c.y / c.w) * 0.5 * ctx.height;
    it.proj.inv_w[i] = 1.0 / c.w;
  }
  it.proj.min_x = std::min({it.proj.x[0], it.proj.x[1], it.proj.x[2]});
  it.proj.max_x = std::max({it.proj.x[0], it.proj.x[1], it.proj.x[2]});
  it.proj.min_y = std::min({it.proj.y[0], it.proj.y[1], it.proj.y[2]});
  it.proj.max_y = std::max({it.proj.y[0], it.proj.y[1], it.proj.y[2]});
  return it;
}

// Every vertex of `a` on the side `side` (+1 eye side, -1 far side) of b's plane, or on it.
bool wholly_on_side(const Item& a, const Item& b, int side, double eps) {
  if (b.eye_side == 0) return true;  // b is edge-on: it hides nothing and is hidden by nothing
  if (b.plane.n == glm::dvec3(0.0)) return false;
  for (const Vec3& p : a.piece.p)
    if (double(side * b.eye_side) * b.plane.distance(p) < -eps) return false;
  return true;
}

enum class Verdict { p_first, q_first, split };

Verdict decide(const Item& p, const Item& q, double eps) {
  // Tests 1-3: depth, x and y extents.
  if (p.w_min >= q.w_max) return Verdict::p_first;
  if (p.proj.max_x <= q.proj.min_x || q.proj.max_x <= p.proj.min_x) return Verdict::p_first;
  if (p.proj.max_y <= q.proj.min_y || q.proj.max_y <= p.proj.min_y) return Verdict::p_first;
  // Tests 4, 5: plane sides.
  if (wholly_on_side(p, q, -1, eps) || wholly_on_side(q, p, +1, eps)) return Verdict::p_first;
  // Reversed 4', 5': Q behind P's plane, or P in front of Q's.
  bool q_first = wholly_on_side(q, p, -1, eps) || wholly_on_side(p, q, +1, eps);
  // Tests 6, 7: exact overlap and the depth order inside it.
  Overlap r = compare_overlap(p.proj, q.proj);
  if (r == Overlap::none || r == Overlap::touching || r == Overlap::a_behind_b) return Verdict::p_first;
  if (q_first || r == Overlap::b_behind_a) return Verdict::q_first;
  return Verdict::split;
}

// Clips the scene's triangles to the near plane in world space and drops what lies wholly
// outside the view volume; the rest become items in scene order.
std::vector<Item> visible_items(const WorldGeometry& world, const Camera& camera, const Context& ctx) {
  const Vec3 forward = camera_forward(camera);
  Plane near_plane{glm::dvec3(forward), glm::dot(glm::dvec3(forward), glm::dvec3(camera.position)) +
                                            double(camera.near_plane)};
  std::vector<Item> items;
  items.reserve(world.triangles.size());
  std::vector<Piece> kept, dropped;
  for (const Piece& source : pieces_from_world(world)) {
    Plane plane = piece_plane(source);
    kept.clear();
    Side side = classify(source, near_plane, ctx.eps);
    if (side == Side::back) continue;
    if (side == Side::spanning) split_piece(source, near_plane, ctx.eps, kept, dropped);
    else kept.push_back(source);
    for (const Piece& piece : kept) {
      Item it = make_item(ctx, piece, plane);
      if (it.w_min > double(camera.far_plane) || it.proj.max_x < 0 || it.proj.min_x > ctx.width ||
          it.proj.max_y < 0 || it.proj.min_y > ctx.height)
        continue;
      items.push_back(it);
    }
    dropped.clear();
  }
  return items;
}

// The algorithm's list: moved (marked) items at the front, then the rest by decreasing
// w_max; and the counts plan_newell reports.
struct NewellList {
  const Context& ctx;
  std::vector<Item> items;
  std::deque<uint32_t> moved;
  std::set<std::pair<double, uint32_t>> sorted;
  uint64_t splits = 0, moves = 0, tests = 0, unresolved = 0;

  NewellList(const Context& c, std::vector<Item> visible) : ctx(c), items(std::move(visible)) {}

  void unmark_all() {
    for (uint32_t i : moved) {
      items[i].moved = false;
      sorted.insert({-items[i].w_max, i});
    }
    moved.clear();
  }
  void remove(uint32_t i) {
    if (items[i].moved) moved.erase(std::find(moved.begin(), moved.end(), i));
    else sorted.erase({-items[i].w_max, i});
    items[i].alive = false;
  }
  // Splits item y by x's plane; the pieces re-enter the sorted list.
  void split(uint32_t y, const Plane& plane) {
    std::vector<Piece> f, b;
    split_piece(items[y].piece, plane, ctx.eps, f, b);
    remove(y);
    unmark_all();
    Plane own = items[y].plane;
    for (auto* list : {&f, &b})
      for (const Piece& piece : *list) {
        items.push_back(make_item(ctx, piece, own));
        uint32_t i = uint32_t(items.size() - 1);
        sorted.insert({-items[i].w_max, i});
      }
    splits++;
  }
  bool crosses(uint32_t x, uint32_t y) const {  // x's plane strictly crosses y
    return items[x].plane.n != glm::dvec3(0.0) &&
           classify(items[y].piece, items[x].plane, ctx.eps) == Side::spanning;
  }

  // Tests P (the list's head) against Q. Returns true when the list changed (Q moved to the
  // front, or an item split): the scan stops and restarts from the new head.
  bool examine(uint32_t p, uint32_t q) {
    tests++;
    Verdict v = decide(items[p], items[q], ctx.eps);
    if (v == Verdict::p_first) return false;
    if (v == Verdict::q_first && !items[q].moved) {
      // Q must be drawn first: move it to the front and mark it.
      sorted.erase({-items[q].w_max, q});
      items[q].moved = true;
      moved.push_front(q);
      moves++;
      return true;
    }
    // A cycle (Q marked: Q ... P is a chain of "before") or an interpenetration: split
    // by a plane that cuts. In a cycle some member's plane cuts another member.
    std::vector<uint32_t> members{p, q};
    if (v == Verdict::q_first)
      for (uint32_t m : moved) {
        if (m == q) break;
        if (m != p) members.push_back(m);
      }
    for (uint32_t x : members)
      for (uint32_t y : members)
        if (x != y && crosses(x, y)) {
          split(y, items[x].plane);
          return true;
        }
    unresolved++;  // nothing cuts within tolerance: draw P anyway
    return false;
  }

  // Draws the head P once no item Q it may overlap has to come first; the items drawn, in
  // order. Gives up after kMaxNewellSteps per item (the rest in the current order).
  std::vector<uint32_t> order() {
    for (uint32_t i = 0; i < uint32_t(items.size()); ++i) sorted.insert({-items[i].w_max, i});
    std::vector<uint32_t> drawn;
    drawn.reserve(items.size());
    uint64_t steps = 0;
    const uint64_t max_steps = kMaxNewellSteps * items.size() + 10000;
    while (!moved.empty() || !sorted.empty()) {
      if (++steps > max_steps || items.size() > kMaxNewellPieces) {
        for (uint32_t i : moved) drawn.push_back(i);
        for (auto& [key, i] : sorted) drawn.push_back(i);
        unresolved += moved.size() + sorted.size();
        break;
      }
      const uint32_t p = moved.empty() ? sorted.begin()->second : moved.front();
      const double p_w_min = items[p].w_min;  // examine() may grow items: no reference kept
      // examine() may change both lists: stop before touching an iterator again.
      bool restart = false;
      for (size_t k = 0; k < moved.size(); ++k)
        if (moved[k] != p && (restart = examine(p, moved[k]))) break;
      if (!restart)
        for (auto it = sorted.begin(); it != sorted.end(); ++it) {
          if (it->second == p) continue;
          if (-it->first <= p_w_min) break;  // sorted by w_max: the rest lie wholly nearer
          if ((restart = examine(p, it->second))) break;
        }
      if (restart) continue;
      drawn.push_back(p);
      remove(p);
    }
    return drawn;
  }
};

}  // namespace

PainterPlan plan_newell(const WorldGeometry& world, const Camera& camera, const RenderSettings& settings) {
  auto t0 = Clock::now();
  const float aspect = float(settings.width) / float(settings.height);
  const DepthConvention convention =
      depth_is_reversed(settings.depth) ? DepthConvention::reversed : DepthConvention::standard;
  Context ctx{glm::dmat4(projection_matrix(camera, aspect, convention) * view_matrix(camera)),
              glm::dvec3(camera.position), double(settings.width), double(settings.height), 0};
  Aabb bounds;
  for (const Vec3& p : world.positions) bounds.extend(p);
  ctx.eps = plane_epsilon(bounds);

  // Clip and cull, then order the items (splitting where the tests cannot decide).
  NewellList list(ctx, visible_items(world, camera, ctx));
  const std::vector<uint32_t> drawn = list.order();

  // Project only what is drawn (split items are gone), in draw order.
  std::vector<Piece> pieces(drawn.size());
  std::vector<uint32_t> identity(drawn.size());
  for (size_t k = 0; k < drawn.size(); ++k) {
    pieces[k] = list.items[drawn[k]].piece;
    identity[k] = uint32_t(k);
  }
  const double order_ms = ms_since(t0);
  PieceGeometry geometry = project_pieces(pieces, camera, settings);
  PainterPlan plan;
  plan.order = screen_order(geometry, identity);
  plan.geometry = std::move(geometry.screen);
  plan.extra["newell_ms"] = order_ms;
  plan.extra["newell_moves"] = double(list.moves);
  plan.extra["newell_splits"] = double(list.splits);
  plan.extra["newell_pieces"] = double(drawn.size());
  plan.extra["newell_tests"] = double(list.tests);
  plan.extra["newell_unresolved"] = double(list.unresolved);
  plan.plan_ms = ms_since(t0);
  return plan;
}

}  // namespace rlab::painter

namespace rlab {

Expected<Frame> render_painter_newell(const Scene& scene, const Camera& camera,
                                      const RenderSettings& settings) {
  WorldGeometry world = flatten(scene);
  painter::PainterPlan plan = painter::plan_newell(world, camera, settings);
  raster::ScreenGeometry original = raster::project_triangles(world, camera, settings);
  return painter::finish_painter(std::move(plan), original, scene, world, camera, settings);
}

}  // namespace rlab
