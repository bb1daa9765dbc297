#include "synth/face_features.h"

#include "synth/paint.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace face::synth {
namespace {

// Candide-3 vertex numbers of one side's features (+x: the face's own left).
struct Side {
  float sign;  // +1 left, −1 right
  int brow_inner, brow_low, brow_top, brow_outer;
  int eye_inner, eye_outer, lid_top, lid_bottom;  // corners and lid margins at mid-eye
  int lid_top_inner, lid_top_outer, lid_bottom_inner, lid_bottom_outer;
  std::array<int, 4> pupil;  // the pupil square
  int nostril, ala, nose_side;
  int lip_corner, upper_lip, lip_peak, inner_upper, inner_lower, lower_lip;
};

constexpr std::array<Side, 2> kSides{{
    {+1, 17, 18, 16, 15, 23, 20, 21, 22, 105, 97, 107, 99, {67, 68, 71, 72}, 75, 111, 25, 88, 79, 33, 81, 83, 85},
    {-1, 50, 51, 49, 48, 56, 53, 54, 55, 106, 98, 108, 100, {69, 70, 73, 74}, 76, 112, 58, 89, 80, 66, 82, 84, 86},
}};

bool is_pupil_vertex(int v) { return v >= 67 && v <= 74; }

cv::Point2f mid(const cv::Point2f& a, const cv::Point2f& b) { return 0.5f * (a + b); }

// Control point that makes a quadratic Bézier from a to b pass through m.
cv::Point2f through(const cv::Point2f& a, const cv::Point2f& m, const cv::Point2f& b) { return 2.0f * m - mid(a, b); }

// The outline between two curves with common ends: a, then b backwards.
std::vector<cv::Point2f> outline(std::vector<cv::Point2f> a, const std::vector<cv::Point2f>& b) {
  a.insert(a.end(), b.rbegin(), b.rend());
  return a;
}

// Texels whose owning triangle passes `keep`.
template <typename Keep>
cv::Mat owner_mask(const FeatureCanvas& c, Keep&& keep) {
  cv::Mat mask = blank_mask(c.bgr);
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      const int t = c.owners.triangle.at<int>(y, x);
      if (t >= 0 && keep(c.triangles[t])) mask.at<float>(y, x) = 1.0f;
    }
  return mask;
}

// Short hair strokes scattered over `region`, each along `direction` ± jitter.
void hair_strokes(FeatureCanvas& c, const cv::Mat& region, const cv::Vec3f& colour, int count, float length,
                  float direction_rad, float jitter_rad, float opacity) {
  cv::Rect box = cv::boundingRect(region > 0.5f);
  if (box.empty()) return;
  cv::Mat strokes = blank_mask(c.bgr), lighter = blank_mask(c.bgr);
  for (int i = 0; i < count; ++i) {
    const cv::Point2f p(static_cast<float>(box.x + c.rng.uniform(0.0, static_cast<double>(box.width))),
                        static_cast<float>(box.y + c.rng.uniform(0.0, static_cast<double>(box.height))));
    if (region.at<float>(static_cast<int>(p.y), static_cast<int>(p.x)) < 0.5f) continue;
    const float angle = direction_rad + static_cast<float>(c.rng.uniform(-1.0, 1.0)) * jitter_rad;
    const cv::Point2f d(std::cos(angle) * length, std::sin(angle) * length);
    stroke(i % 3 == 0 ? lighter : strokes, {p - 0.5f * d, p + 0.5f * d}, 1.0f);
  }
  blend(c.bgr, strokes.mul(region), colour * 0.6f, opacity);
  blend(c.bgr, lighter.mul(region), colour * 1.6f, 0.5f * opacity);
}

// Iris inscribed in the pupil square, so that eyeball yaw moves all of it;
// radial streaks, a darker limbal ring, the pupil and a catch light.
void paint_iris(FeatureCanvas& c, const Side& s, const cv::Mat& pupil_square) {
  cv::Point2f centre(0, 0);
  for (int v : s.pupil) centre += 0.25f * c.at(v);
  const float radius = 0.48f * std::min(std::abs(c.at(s.pupil[0]).x - c.at(s.pupil[2]).x),
                                        std::abs(c.at(s.pupil[0]).y - c.at(s.pupil[1]).y));
  cv::Mat iris = blank_mask(c.bgr), streaks = blank_mask(c.bgr), ring = blank_mask(c.bgr), pupil = blank_mask(c.bgr),
          glint = blank_mask(c.bgr);
  fill_circle(iris, centre, radius);
  iris = iris.mul(pupil_square);
  for (int k = 0; k < 36; ++k) {
    const float a =
        static_cast<float>(k) * static_cast<float>(CV_PI) / 18.0f + static_cast<float>(c.rng.uniform(0.0, 0.15));
    const cv::Point2f d(std::cos(a), std::sin(a));
    stroke(streaks, {centre + 0.35f * radius * d, centre + 0.95f * radius * d}, 1.0f, k % 2 ? 1.0f : 0.6f);
  }
  circle_outline(ring, centre, 0.92f * radius, 0.18f * radius);
  fill_circle(pupil, centre, 0.4f * radius);
  fill_circle(glint, centre + cv::Point2f(-0.35f * radius, -0.35f * radius), 0.16f * radius);
  blend(c.bgr, iris, c.look.iris, 1.0f, 0.5f);
  blend(c.bgr, streaks.mul(iris), c.look.iris * 1.5f, 0.5f);
  blend(c.bgr, ring.mul(iris), c.look.iris * 0.45f, 0.8f, 0.6f);
  blend(c.bgr, pupil.mul(iris), cv::Vec3f(12, 12, 14), 1.0f, 0.4f);
  blend(c.bgr, glint.mul(iris), cv::Vec3f(250, 250, 250), 0.9f, 0.4f);
}

}  // namespace

cv::Point2f FeatureCanvas::at(int vertex) const {
  const Eigen::Vector2f t = space.texel_of(model.vertices[vertex]);
  return {t.x(), t.y()};
}

cv::Point2f FeatureCanvas::at(float x, float y) const {
  const Eigen::Vector2f t = space.texel_of(x, y);
  return {t.x(), t.y()};
}

void paint_hair(FeatureCanvas& c) {
  // Hairline: a wavy curve, lower at the temples; everything above is hair.
  std::vector<cv::Point2f> outline;
  for (int i = 0; i <= 48; ++i) {
    const float x = -0.7f + 1.4f * static_cast<float>(i) / 48.0f;
    const float y = 0.86f - 0.22f * (x / 0.6f) * (x / 0.6f) + 0.012f * std::sin(23.0f * x + 1.3f);
    outline.push_back(c.at(x, y));
  }
  outline.push_back(c.at(0.7f, 1.2f));
  outline.push_back(c.at(-0.7f, 1.2f));
  cv::Mat hair = blank_mask(c.bgr);
  fill_polygon(hair, outline);
  cv::GaussianBlur(hair, hair, cv::Size(), 1.5);
  blend(c.bgr, hair, c.look.hair, 0.95f);
  hair_strokes(c, hair, c.look.hair, 2500, c.texels(0.08f), -1.35f, 0.5f, 0.9f);
}

void paint_brows(FeatureCanvas& c) {
  for (const Side& s : kSides) {
    const cv::Point2f inner_top = c.at(s.brow_inner) + cv::Point2f(0, -c.texels(0.03f));
    const cv::Point2f inner_bottom = c.at(s.brow_inner) + cv::Point2f(0, c.texels(0.005f));
    const cv::Point2f outer = c.at(s.brow_outer);
    const auto top = bezier(inner_top, through(inner_top, c.at(s.brow_top), outer), outer);
    const auto bottom = bezier(inner_bottom, through(inner_bottom, c.at(s.brow_low), outer), outer);
    cv::Mat brow = blank_mask(c.bgr);
    fill_polygon(brow, outline(top, bottom));
    blend(c.bgr, brow, c.look.brow, 0.55f, 2.0f);
    cv::GaussianBlur(brow, brow, cv::Size(), 1.0);
    // Hairs lean outwards and up from the inner end, flatter towards the tail.
    hair_strokes(c, brow, c.look.brow, 350, c.texels(0.035f), s.sign > 0 ? -0.35f : static_cast<float>(CV_PI) + 0.35f,
                 0.35f, 0.9f);
  }
}

void paint_eyes(FeatureCanvas& c) {
  const cv::Mat eye_surface = owner_mask(c, [](const std::array<int, 3>& t) {
    return is_pupil_vertex(t[0]) || is_pupil_vertex(t[1]) || is_pupil_vertex(t[2]);
  });
  const cv::Mat pupil_square = owner_mask(c, [](const std::array<int, 3>& t) {
    return is_pupil_vertex(t[0]) && is_pupil_vertex(t[1]) && is_pupil_vertex(t[2]);
  });
  const cv::Vec3f sclera(222, 228, 236), lash(28, 30, 38), pink(140, 140, 205);
  for (const Side& s : kSides) {
    const cv::Point2f inner = c.at(s.eye_inner), outer = c.at(s.eye_outer);
    const float eye_width = static_cast<float>(cv::norm(outer - inner));
    // Shadow of the brow ridge over the lid, and the lid crease.
    const cv::Point2f lid_top = c.at(s.lid_top);
    cv::Mat socket = blank_mask(c.bgr);
    fill_ellipse(socket, mid(inner, outer) + cv::Point2f(0, -c.texels(0.02f)),
                 cv::Size2f(0.6f * eye_width, c.texels(0.075f)));
    blend(c.bgr, socket, c.look.skin * 0.72f, 0.45f, c.texels(0.03f));
    cv::Mat crease = blank_mask(c.bgr);
    stroke(crease, bezier(inner, lid_top + cv::Point2f(0, -c.texels(0.06f)), outer + cv::Point2f(0, -c.texels(0.01f))),
           c.texels(0.008f));
    blend(c.bgr, crease, c.look.skin * 0.45f, 0.5f, 1.2f);

    // Sclera, shaded towards the corners; caruncle pink at the inner corner.
    cv::Mat white = blank_mask(c.bgr);
    fill_polygon(white, {inner, c.at(s.lid_top_inner), lid_top, c.at(s.lid_top_outer), outer, c.at(s.lid_bottom_outer),
                         c.at(s.lid_bottom), c.at(s.lid_bottom_inner)});
    cv::dilate(white, white, cv::Mat(), cv::Point(-1, -1), 2);
    white = white.mul(eye_surface);
    blend(c.bgr, white, sclera, 1.0f, 0.6f);
    cv::Mat corners = blank_mask(c.bgr);
    fill_circle(corners, inner, 0.2f * eye_width);
    fill_circle(corners, outer, 0.2f * eye_width, 0.7f);
    cv::GaussianBlur(corners, corners, cv::Size(), 0.08 * eye_width);
    blend(c.bgr, corners.mul(white), sclera * 0.7f, 0.8f);
    cv::Mat caruncle = blank_mask(c.bgr);
    fill_circle(caruncle, inner + (outer - inner) * 0.06f, 0.06f * eye_width);
    blend(c.bgr, caruncle.mul(eye_surface), pink, 0.8f, 1.0f);

    paint_iris(c, s, pupil_square);

    // Lash line along the upper lid margin, a finer line along the lower one.
    cv::Mat lashes = blank_mask(c.bgr), lower = blank_mask(c.bgr);
    stroke(lashes, {inner, c.at(s.lid_top_inner), lid_top, c.at(s.lid_top_outer), outer + (outer - inner) * 0.04f},
           c.texels(0.012f));
    stroke(lower, {inner, c.at(s.lid_bottom_inner), c.at(s.lid_bottom), c.at(s.lid_bottom_outer), outer},
           c.texels(0.005f));
    blend(c.bgr, lashes, lash, 0.95f, 0.6f);
    blend(c.bgr, lower, c.look.skin * 0.55f, 0.7f, 0.6f);
    // A soft shadow under the eye.
    cv::Mat under = blank_mask(c.bgr);
    stroke(under,
           bezier(inner + cv::Point2f(0, c.texels(0.03f)), c.at(s.lid_bottom) + cv::Point2f(0, c.texels(0.07f)),
                  outer + cv::Point2f(0, c.texels(0.02f))),
           c.texels(0.02f));
    blend(c.bgr, under, c.look.skin * 0.7f, 0.35f, c.texels(0.012f));
  }
}

void paint_nose(FeatureCanvas& c) {
  for (const Side& s : kSides) {
    const cv::Point2f nostril = c.at(s.nostril), ala = c.at(s.ala);
    cv::Mat hole = blank_mask(c.bgr), groove = blank_mask(c.bgr);
    fill_ellipse(hole, nostril + cv::Point2f(0, c.texels(0.01f)), cv::Size2f(c.texels(0.032f), c.texels(0.016f)),
                 s.sign * 20.0f);
    blend(c.bgr, hole, cv::Vec3f(35, 38, 60), 0.9f, 1.2f);
    // The crease round the nose wing, and the fold from it towards the mouth.
    const cv::Point2f side = c.at(s.nose_side);
    stroke(groove, bezier(side, ala + cv::Point2f(s.sign * c.texels(0.05f), -c.texels(0.01f)), ala), c.texels(0.01f));
    stroke(groove,
           bezier(ala + cv::Point2f(s.sign * c.texels(0.03f), 0), c.at(s.sign * 0.25f, -0.33f),
                  c.at(s.sign * 0.27f, -0.47f)),
           c.texels(0.012f), 0.6f);
    blend(c.bgr, groove, c.look.skin * 0.55f, 0.5f, c.texels(0.008f));
  }
  // Shadowed sides of the nose bridge, darker on the side away from the light.
  cv::Mat bridge = blank_mask(c.bgr);
  stroke(bridge, bezier(c.at(0.06f, 0.16f), c.at(0.075f, 0.0f), c.at(0.11f, -0.17f)), c.texels(0.035f), 0.7f);
  stroke(bridge, bezier(c.at(-0.06f, 0.16f), c.at(-0.075f, 0.0f), c.at(-0.11f, -0.17f)), c.texels(0.035f), 1.0f);
  blend(c.bgr, bridge, c.look.skin * 0.7f, 0.45f, c.texels(0.02f));
  cv::Mat wings = blank_mask(c.bgr);
  for (const Side& s : kSides)
    fill_circle(wings, c.at(s.ala) + cv::Point2f(-s.sign * c.texels(0.02f), -c.texels(0.02f)), c.texels(0.045f));
  blend(c.bgr, wings, c.look.skin * 0.75f, 0.35f, c.texels(0.015f));
  cv::Mat tip = blank_mask(c.bgr);
  fill_ellipse(tip, c.at(5) + cv::Point2f(0, -c.texels(0.02f)), cv::Size2f(c.texels(0.04f), c.texels(0.03f)));
  blend(c.bgr, tip, cv::Vec3f(235, 240, 250), 0.3f, c.texels(0.02f));
}

void paint_mouth(FeatureCanvas& c) {
  const Side &l = kSides[0], &r = kSides[1];
  cv::Mat upper = blank_mask(c.bgr), lower = blank_mask(c.bgr), line = blank_mask(c.bgr);
  fill_polygon(upper, {c.at(l.lip_corner), c.at(l.upper_lip), c.at(l.lip_peak), c.at(7), c.at(r.lip_peak),
                       c.at(r.upper_lip), c.at(r.lip_corner), c.at(r.inner_upper), c.at(87), c.at(l.inner_upper)});
  fill_polygon(lower, {c.at(l.lip_corner), c.at(l.inner_lower), c.at(40), c.at(r.inner_lower), c.at(r.lip_corner),
                       c.at(r.lower_lip), c.at(8), c.at(l.lower_lip)});
  blend(c.bgr, upper, c.look.lip * 0.9f, 0.9f, 0.8f);
  blend(c.bgr, lower, c.look.lip, 0.9f, 0.8f);
  // Fine vertical lip wrinkles and a highlight on the lower lip.
  cv::Mat wrinkles = blank_mask(c.bgr);
  for (float x = -0.2f; x <= 0.2f; x += 0.012f) {
    const float jitter = static_cast<float>(c.rng.uniform(-0.004, 0.004));
    stroke(wrinkles, {c.at(x + jitter, -0.40f), c.at(x, -0.53f)}, 1.0f, 0.6f);
  }
  blend(c.bgr, wrinkles.mul(upper + lower), c.look.lip * 0.6f, 0.6f);
  cv::Mat shine = blank_mask(c.bgr);
  fill_ellipse(shine, c.at(0.0f, -0.49f), cv::Size2f(c.texels(0.07f), c.texels(0.012f)));
  blend(c.bgr, shine, cv::Vec3f(220, 225, 245), 0.35f, c.texels(0.01f));
  stroke(line,
         {c.at(l.lip_corner) + cv::Point2f(c.texels(0.01f), 0), c.at(l.inner_upper), c.at(87), c.at(r.inner_upper),
          c.at(r.lip_corner) - cv::Point2f(c.texels(0.01f), 0)},
         c.texels(0.01f));
  blend(c.bgr, line, c.look.lip * 0.35f, 0.95f, 0.6f);
  // Philtrum ridges and the shadow under the lower lip.
  cv::Mat shade = blank_mask(c.bgr);
  stroke(shade, {c.at(0.035f, -0.39f), c.at(0.025f, -0.28f)}, c.texels(0.008f));
  stroke(shade, {c.at(-0.035f, -0.39f), c.at(-0.025f, -0.28f)}, c.texels(0.008f));
  fill_ellipse(shade, c.at(0.0f, -0.575f), cv::Size2f(c.texels(0.09f), c.texels(0.02f)));
  blend(c.bgr, shade, c.look.skin * 0.65f, 0.35f, c.texels(0.01f));
  // The slits no triangle covers inside the lips show the mouth's inside in
  // the rendered frame (scene.h); give their texels that colour too.
  const cv::Vec3f interior(static_cast<float>(kMouthInterior[0]), static_cast<float>(kMouthInterior[1]),
                           static_cast<float>(kMouthInterior[2]));
  for (int y = 0; y < c.bgr.rows; ++y)
    for (int x = 0; x < c.bgr.cols; ++x)
      if (c.owners.triangle.at<int>(y, x) < 0 && (upper.at<float>(y, x) > 0.5f || lower.at<float>(y, x) > 0.5f))
        c.bgr.at<cv::Vec3f>(y, x) = interior;
}

}  // namespace face::synth
