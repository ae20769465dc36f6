#pragma once
// The colour legend.  The pictures carry no text, so every overlay is told
// apart by colour alone; legend_text() is what --help prints, generated from
// the same table the drawing code uses so the two cannot drift apart.

#include <string>

namespace hallux::render {

struct Rgb {
  float r, g, b;
};

namespace palette {
inline constexpr Rgb kSky{0.86f, 0.89f, 0.93f};
inline constexpr Rgb kGround{0.66f, 0.67f, 0.64f};
inline constexpr Rgb kGrid{0.42f, 0.43f, 0.42f};
inline constexpr Rgb kBlock{0.62f, 0.58f, 0.50f};      // terrain boxes' tops (--terrain)
inline constexpr Rgb kBlockSide{0.47f, 0.44f, 0.38f};  // the walls between terrain heights
inline constexpr Rgb kBody{0.70f, 0.73f, 0.78f};       // robot links
inline constexpr Rgb kToe{1.00f, 0.42f, 0.00f};        // toe links (toe model only)
inline constexpr Rgb kLeftStep{0.15f, 0.35f, 0.95f};   // left footstep outlines
inline constexpr Rgb kRightStep{0.90f, 0.12f, 0.12f};  // right footstep outlines
inline constexpr Rgb kCom{0.95f, 0.80f, 0.00f};        // CoM ground projection
inline constexpr Rgb kIcp{0.05f, 0.65f, 0.15f};        // ICP: disc measured, ring desired
inline constexpr Rgb kCmp{0.75f, 0.05f, 0.75f};        // CMP/CoP: disc measured, ring desired
inline constexpr Rgb kGrfFoot{0.00f, 0.70f, 0.85f};    // GRF arrow of a foot (heel part)
inline constexpr Rgb kGrfToe{1.00f, 0.42f, 0.00f};     // GRF arrow of a toe link
inline constexpr Rgb kJointAxis{0.10f, 0.10f, 0.10f};  // joint-axis markers (--joint-axes)
}  // namespace palette

// One line per colour: "  blue outline   left footstep (planned)" and so on.
std::string legend_text();

}  // namespace hallux::render
