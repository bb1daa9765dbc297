#pragma once
// Which Candide-3 vertex stands for which iBUG 300-W landmark (68-point
// markup, 0-based; image-left points are the subject's right, Candide x < 0).
// Only landmarks with a clear Candide counterpart are listed: the jaw line
// (Candide has five contour vertices a side), brows, eyes and lids, nose and
// both lip contours. The jaw line is weighted down: Candide's contour is a
// mask edge, not the true jaw.

#include <array>

namespace face {

struct LandmarkMatch {
  int landmark;  // iBUG index
  int vertex;    // Candide vertex index
  float weight;  // relative trust in the fit
};

inline constexpr std::array<LandmarkMatch, 49> kLandmarkToCandide{{
    // jaw line, subject's right to left
    {0, 62, 0.3f}, {3, 61, 0.3f}, {5, 63, 0.3f}, {7, 65, 0.3f}, {8, 10, 0.5f},
    {9, 32, 0.3f}, {11, 30, 0.3f}, {13, 28, 0.3f}, {16, 29, 0.3f},
    // eyebrows: right (17 outer .. 21 inner), left (22 inner .. 26 outer)
    {17, 48, 0.7f}, {19, 49, 0.7f}, {21, 50, 0.7f}, {22, 17, 0.7f}, {24, 16, 0.7f}, {26, 15, 0.7f},
    // nose: bridge, tip, nostrils, subnasale
    {27, 4, 0.7f}, {30, 5, 1.0f}, {31, 112, 1.0f}, {33, 6, 1.0f}, {35, 111, 1.0f},
    // right eye: outer corner, upper lid, inner corner, lower lid
    {36, 53, 1.0f}, {37, 96, 0.8f}, {38, 104, 0.8f}, {39, 56, 1.0f}, {40, 110, 0.8f}, {41, 102, 0.8f},
    // left eye: inner corner, upper lid, outer corner, lower lid
    {42, 23, 1.0f}, {43, 103, 0.8f}, {44, 95, 0.8f}, {45, 20, 1.0f}, {46, 101, 0.8f}, {47, 109, 0.8f},
    // outer lips: corners, upper lip, lower lip
    {48, 64, 1.0f}, {50, 80, 0.8f}, {51, 7, 1.0f}, {52, 79, 0.8f}, {54, 31, 1.0f},
    {56, 85, 0.8f}, {57, 8, 1.0f}, {58, 86, 0.8f},
    // inner lips: corners, upper (61-63), lower (65-67)
    {60, 89, 0.8f}, {61, 82, 0.8f}, {62, 87, 0.8f}, {63, 81, 0.8f}, {64, 88, 0.8f},
    {65, 83, 0.8f}, {66, 40, 0.8f}, {67, 84, 0.8f},
    {28, 94, 0.5f},
}};

}  // namespace face
