#include "client/render.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace ridgeline {
namespace {

using Vec3 = std::array<double, 3>;
using Rgb = std::array<double, 3>;

constexpr int kLegendRowPixels = 22;

Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
          a[0] * b[1] - a[1] * b[0]};
}
double Dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 Normalized(const Vec3& v) {
  const double n = std::sqrt(Dot(v, v));
  return n > 0 ? Vec3{v[0] / n, v[1] / n, v[2] / n} : Vec3{0, 0, 1};
}

// A camera: screen right, screen up, and toward the viewer.
struct Camera {
  Vec3 right, up, toward;
};

Camera CameraFor(RenderView view) {
  Vec3 toward, world_up = {0, 0, 1};
  switch (view) {
    case RenderView::kIso:
      toward = Normalized({1, -1.3, 0.9});
      break;
    case RenderView::kTop:
      toward = {0, 0, 1};
      world_up = {0, 1, 0};
      break;
    case RenderView::kFront:
      toward = {0, -1, 0};
      break;
    case RenderView::kSide:
      toward = {1, 0, 0};
      break;
  }
  const Vec3 right = Normalized(Cross(world_up, toward));
  return {right, Cross(toward, right), toward};
}

// Hue (turns) to a colour of saturation s and value v.
Rgb Hsv(double hue, double s, double v) {
  hue = hue - std::floor(hue);
  const double h = hue * 6;
  const int i = static_cast<int>(h) % 6;
  const double f = h - std::floor(h);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i) {
    case 0:
      return {v, t, p};
    case 1:
      return {q, v, p};
    case 2:
      return {p, v, t};
    case 3:
      return {p, q, v};
    case 4:
      return {t, p, v};
    default:
      return {v, p, q};
  }
}

// Golden-angle hues keep neighbouring indices far apart in colour.
Rgb CurveColour(int32_t curve) {
  return curve < 0 ? Rgb{0.1, 0.1, 0.1}
                   : Hsv(0.02 + 0.618034 * curve, 0.9, 0.85);
}
Rgb PatchTint(int32_t patch) {
  return patch < 0 ? Rgb{0.8, 0.8, 0.8}
                   : Hsv(0.55 + 0.618034 * patch, 0.28, 0.97);
}

struct CornerStyle {
  const char* label;
  Rgb fill;
};

CornerStyle StyleOf(CornerKind kind) {
  switch (kind) {
    case CornerKind::kJunction:
      return {"junction", {0.85, 0.1, 0.1}};
    case CornerKind::kTurn:
      return {"turn", {0.1, 0.35, 0.9}};
    case CornerKind::kTerminus:
      return {"terminus", {0.1, 0.65, 0.2}};
    case CornerKind::kTip:
      return {"tip", {0.6, 0.1, 0.75}};
    case CornerKind::kOpenEnd:
      return {"open end", {1, 1, 1}};
  }
  return {"?", {0, 0, 0}};
}

void Marker(cairo_t* cr, CornerKind kind, double x, double y, double r) {
  cairo_new_path(cr);  // Text leaves a current point an arc would join.
  switch (kind) {
    case CornerKind::kTurn:
      cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r);
      break;
    case CornerKind::kTerminus:
      cairo_move_to(cr, x, y - 1.2 * r);
      cairo_line_to(cr, x + 1.1 * r, y + 0.8 * r);
      cairo_line_to(cr, x - 1.1 * r, y + 0.8 * r);
      cairo_close_path(cr);
      break;
    case CornerKind::kTip:
      cairo_move_to(cr, x, y - 1.3 * r);
      cairo_line_to(cr, x + 1.3 * r, y);
      cairo_line_to(cr, x, y + 1.3 * r);
      cairo_line_to(cr, x - 1.3 * r, y);
      cairo_close_path(cr);
      break;
    default:
      cairo_arc(cr, x, y, r, 0, 2 * M_PI);
      break;
  }
  const Rgb fill = StyleOf(kind).fill;
  cairo_set_source_rgb(cr, fill[0], fill[1], fill[2]);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, std::min(1.2, r / 3));
  cairo_stroke(cr);
}

// +1 when `mesh` is closed (every edge in exactly two faces) and its faces
// turn outward, -1 when closed and inward, 0 otherwise. On a closed mesh
// the faces turned away from the viewer are hidden behind the others, and
// drawing them anyway lets the long slivers of CAD exports, sorted by
// their centres, paint over the faces in front.
int ClosedOrientation(const MeshArrays& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  double volume = 0;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
    volume += Dot(mesh.positions[t[0]],
                  Cross(mesh.positions[t[1]], mesh.positions[t[2]]));
  }
  for (const auto& [edge, count] : uses) {
    if (count != 2) return 0;
  }
  return volume > 0 ? 1 : volume < 0 ? -1 : 0;
}

// What the painter draws, back to front.
struct Item {
  double depth;
  enum Kind { kFace, kEdge, kCorner } kind;
  uint32_t index;
};

// One view of the mesh into the square [x0, x0 + size)^2 of `cr`.
class PanelPainter {
 public:
  PanelPainter(const MeshArrays& mesh, const DetectionResult& result,
               const Camera& camera, double x0, double size)
      : mesh_(mesh), result_(result), camera_(camera) {
    Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    for (const Vec3& p : mesh.positions) {
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
    center_ = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    double radius = 0;
    for (const Vec3& p : mesh.positions) {
      radius = std::max(radius, std::sqrt(Dot(Sub(p), Sub(p))));
    }
    radius_ = radius > 0 ? radius : 1;
    scale_ = 0.47 * size / radius_;
    // Lines and markers keep their proportion to the picture: 2.4 and 4.5
    // pixels in a 512-pixel view, never thinner than a hairline.
    line_width_ = std::max(0.8, size / 213);
    marker_radius_ = std::max(1.8, size / 114);
    cx_ = x0 + size / 2;
    cy_ = size / 2;
    orientation_ = ClosedOrientation(mesh);
  }

  void Paint(cairo_t* cr) const {
    std::vector<Item> items = Items();
    std::sort(items.begin(), items.end(),
              [](const Item& a, const Item& b) { return a.depth < b.depth; });
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (const Item& item : items) {
      if (item.kind == Item::kFace) DrawFace(cr, item.index);
      if (item.kind == Item::kEdge) DrawEdge(cr, item.index);
      if (item.kind == Item::kCorner) DrawCorner(cr, item.index);
    }
  }

 private:
  Vec3 Sub(const Vec3& p) const {
    return {p[0] - center_[0], p[1] - center_[1], p[2] - center_[2]};
  }
  double Depth(uint32_t v) const {
    return Dot(Sub(mesh_.positions[v]), camera_.toward);
  }
  void Project(uint32_t v, double* x, double* y) const {
    const Vec3 p = Sub(mesh_.positions[v]);
    *x = cx_ + scale_ * Dot(p, camera_.right);
    *y = cy_ - scale_ * Dot(p, camera_.up);
  }

  // The sign of face `t`'s normal along the direction toward the viewer.
  double FacingViewer(const std::array<uint32_t, 3>& t) const {
    const Vec3& a = mesh_.positions[t[0]];
    const Vec3& b = mesh_.positions[t[1]];
    const Vec3& c = mesh_.positions[t[2]];
    return Dot(Cross({b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                     {c[0] - a[0], c[1] - a[1], c[2] - a[2]}),
               camera_.toward);
  }

  std::vector<Item> Items() const {
    std::vector<Item> items;
    // Lines and markers lie on the surface: a small bias toward the viewer
    // keeps the faces they bound from covering them.
    const double bias = 0.01 * radius_;
    for (uint32_t f = 0; f < mesh_.triangles.size(); ++f) {
      const auto& t = mesh_.triangles[f];
      if (orientation_ != 0 && orientation_ * FacingViewer(t) < 0) continue;
      items.push_back(
          {(Depth(t[0]) + Depth(t[1]) + Depth(t[2])) / 3, Item::kFace, f});
    }
    for (uint32_t e = 0; e < result_.edges.size(); ++e) {
      const double d =
          std::max(Depth(result_.edges[e].v0), Depth(result_.edges[e].v1));
      items.push_back({d + bias, Item::kEdge, e});
    }
    for (uint32_t c = 0; c < result_.corners.size(); ++c) {
      items.push_back(
          {Depth(result_.corners[c].vertex) + 2 * bias, Item::kCorner, c});
    }
    return items;
  }

  void DrawFace(cairo_t* cr, uint32_t f) const {
    const auto& t = mesh_.triangles[f];
    const Vec3& a = mesh_.positions[t[0]];
    const Vec3& b = mesh_.positions[t[1]];
    const Vec3& c = mesh_.positions[t[2]];
    const Vec3 n = Normalized(Cross({b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                                    {c[0] - a[0], c[1] - a[1], c[2] - a[2]}));
    const Vec3 light = Normalized(
        {camera_.toward[0] + 0.4 * camera_.right[0] + 0.6 * camera_.up[0],
         camera_.toward[1] + 0.4 * camera_.right[1] + 0.6 * camera_.up[1],
         camera_.toward[2] + 0.4 * camera_.right[2] + 0.6 * camera_.up[2]});
    const double shade = 0.4 + 0.6 * std::fabs(Dot(n, light));
    const int32_t patch = f < result_.patches.face_patch.size()
                              ? result_.patches.face_patch[f]
                              : -1;
    const Rgb tint = PatchTint(patch);
    double x, y;
    for (int k = 0; k < 3; ++k) {
      Project(t[k], &x, &y);
      k == 0 ? cairo_move_to(cr, x, y) : cairo_line_to(cr, x, y);
    }
    cairo_close_path(cr);
    cairo_set_source_rgb(cr, tint[0] * shade, tint[1] * shade, tint[2] * shade);
    // The stroke in the fill colour closes the hairline seams that
    // anti-aliasing leaves between neighbouring triangles.
    cairo_set_line_width(cr, 0.7);
    cairo_fill_preserve(cr);
    cairo_stroke(cr);
  }

  void DrawEdge(cairo_t* cr, uint32_t e) const {
    const int32_t curve = e < result_.feature_edge_curves.size()
                              ? result_.feature_edge_curves[e]
                              : -1;
    const Rgb colour = CurveColour(curve);
    double x, y;
    Project(result_.edges[e].v0, &x, &y);
    cairo_move_to(cr, x, y);
    Project(result_.edges[e].v1, &x, &y);
    cairo_line_to(cr, x, y);
    cairo_set_source_rgb(cr, colour[0], colour[1], colour[2]);
    cairo_set_line_width(cr, line_width_);
    cairo_stroke(cr);
  }

  void DrawCorner(cairo_t* cr, uint32_t c) const {
    double x, y;
    Project(result_.corners[c].vertex, &x, &y);
    Marker(cr, result_.corners[c].kind, x, y, marker_radius_);
  }

  const MeshArrays& mesh_;
  const DetectionResult& result_;
  const Camera camera_;
  Vec3 center_;
  double radius_ = 1, scale_ = 1, cx_ = 0, cy_ = 0;
  int orientation_ = 0;  // ClosedOrientation of the mesh.
  double line_width_ = 2.4, marker_radius_ = 4.5;
};

void Text(cairo_t* cr, double x, double y, const std::string& text) {
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

// The legend: title and counts on the first row, corner kinds on the
// second.
void PaintLegend(cairo_t* cr, const DetectionResult& result,
                 const RenderOptions& options, double top) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13);
  const std::string counts = absl::StrCat(
      options.title.empty() ? "" : options.title + ":  ", result.curves.size(),
      " curves (one colour each), ", result.patches.patches.size(),
      " patches (tinted), ", result.corners.size(), " corners");
  Text(cr, 10, top + 16, counts);
  std::map<CornerKind, int> kinds;
  for (const Corner& c : result.corners) ++kinds[c.kind];
  double x = 16;
  const double y = top + kLegendRowPixels + 12;
  for (CornerKind kind :
       {CornerKind::kJunction, CornerKind::kTurn, CornerKind::kTerminus,
        CornerKind::kTip, CornerKind::kOpenEnd}) {
    Marker(cr, kind, x, y - 4, 5);
    const std::string label =
        absl::StrCat(StyleOf(kind).label, " ", kinds[kind]);
    Text(cr, x + 10, y, label);
    cairo_text_extents_t extents;
    cairo_text_extents(cr, label.c_str(), &extents);
    x += extents.x_advance + 34;
  }
}

void PaintAll(cairo_t* cr, const MeshArrays& mesh,
              const DetectionResult& result, const RenderOptions& options) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const double size = options.panel_pixels;
  for (size_t i = 0; i < options.views.size(); ++i) {
    PanelPainter(mesh, result, CameraFor(options.views[i]), i * size, size)
        .Paint(cr);
  }
  if (options.legend) PaintLegend(cr, result, options, size);
}

int Width(const RenderOptions& o) {
  return o.panel_pixels * static_cast<int>(std::max<size_t>(o.views.size(), 1));
}
int Height(const RenderOptions& o) {
  return o.panel_pixels + (o.legend ? 2 * kLegendRowPixels + 6 : 0);
}

cairo_status_t AppendBytes(void* closure, const unsigned char* data,
                           unsigned int length) {
  static_cast<std::string*>(closure)->append(
      reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

absl::Status Check(const MeshArrays& mesh, const RenderOptions& options) {
  if (options.views.empty())
    return absl::InvalidArgumentError("no views to render");
  if (options.panel_pixels < 32 || options.panel_pixels > 4096) {
    return absl::InvalidArgumentError(
        "panel size must be in [32, 4096] pixels");
  }
  if (mesh.positions.empty())
    return absl::InvalidArgumentError("the mesh has no vertices");
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::vector<RenderView>> ParseRenderViews(
    const std::string& list) {
  std::vector<RenderView> views;
  for (absl::string_view name :
       absl::StrSplit(list, ',', absl::SkipWhitespace())) {
    if (name == "iso")
      views.push_back(RenderView::kIso);
    else if (name == "top")
      views.push_back(RenderView::kTop);
    else if (name == "front")
      views.push_back(RenderView::kFront);
    else if (name == "side")
      views.push_back(RenderView::kSide);
    else
      return absl::InvalidArgumentError(
          absl::StrCat("--views: unknown view \"", name,
                       "\" (known: iso, top, front, side)"));
  }
  if (views.empty())
    return absl::InvalidArgumentError("--views: no view given");
  return views;
}

absl::StatusOr<std::string> RenderPng(const MeshArrays& mesh,
                                      const DetectionResult& result,
                                      const RenderOptions& options) {
  if (absl::Status ok = Check(mesh, options); !ok.ok()) return ok;
  cairo_surface_t* surface = cairo_image_surface_create(
      CAIRO_FORMAT_RGB24, Width(options), Height(options));
  cairo_t* cr = cairo_create(surface);
  PaintAll(cr, mesh, result, options);
  cairo_destroy(cr);
  std::string png;
  const cairo_status_t status =
      cairo_surface_write_to_png_stream(surface, AppendBytes, &png);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    return absl::InternalError(
        absl::StrCat("cairo: ", cairo_status_to_string(status)));
  }
  return png;
}

absl::Status RenderToFile(const MeshArrays& mesh, const DetectionResult& result,
                          const RenderOptions& options,
                          const std::string& path) {
  if (absl::Status ok = Check(mesh, options); !ok.ok()) return ok;
  cairo_surface_t* surface = nullptr;
  if (absl::EndsWith(path, ".svg")) {
    surface =
        cairo_svg_surface_create(path.c_str(), Width(options), Height(options));
  } else if (absl::EndsWith(path, ".png")) {
    surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, Width(options),
                                         Height(options));
  } else {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": render writes .png or .svg"));
  }
  cairo_t* cr = cairo_create(surface);
  PaintAll(cr, mesh, result, options);
  cairo_destroy(cr);
  cairo_status_t status =
      absl::EndsWith(path, ".png")
          ? cairo_surface_write_to_png(surface, path.c_str())
          : CAIRO_STATUS_SUCCESS;
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    return absl::FailedPreconditionError(absl::StrCat(
        "cannot write ", path, ": ", cairo_status_to_string(status)));
  }
  return absl::OkStatus();
}

}  // namespace ridgeline
