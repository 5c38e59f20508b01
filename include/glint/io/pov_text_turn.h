#pragma once
// POV-Ray 3.7 turns every text object by 0.001° about x, then y, then z before the scene's own
// transforms (measured with trace(): the bottom edge of a row of underscores climbs by
// 1.7453e-5 per unit of x, π/180000, and the front face dips likewise; undone by
// `rotate -0.001*z rotate -0.001*y rotate -0.001*x`, the edges come out at the font's own
// coordinates to 1e-12). The SDL reader gives an imported text this turn so that its glyph edges
// fall where POV-Ray's do (a pixel centre 6e-5 from an edge decided 8 sample scenes), and
// export-pov undoes it so that POV-Ray draws glint's text where glint does.
namespace glint {

constexpr double k_pov_text_turn_degrees = 0.001;

} // namespace glint
