#pragma once
// A foisph scene written as a keyword deck of the subset `foisph import`
// reads: the generated particles as *NODE + *ELEMENT_SPH, each body a *PART
// with *SECTION_SPH, *MAT_NULL and *EOS_GRUNEISEN, its initial velocity, and
// each penalty wall as *RIGIDWALL_PLANAR_ID on the body's node set, each
// composite [[shell]] part as *NODE + *ELEMENT_SHELL with *SECTION_SHELL,
// MAT_054 and its clamps (*BOUNDARY_SPC_SET), and its particle contact as
// *CONTACT_AUTOMATIC_NODES_TO_SURFACE. Cards
// are free format (commas) with numbers to 17 digits, so the deck reads back
// to the same doubles. The scene's keys that no card holds (output
// settings, contact damping, the body's pitch) follow as "$ foisph:"
// comment lines, which other keyword readers skip.
#include <string>

namespace foisph::deck {

/// The deck of the scene file `scene_path`. Throws DeckError for what the
/// subset cannot hold (metal shells, blade rows, a non-Gruneisen EOS,
/// particle walls, a radial velocity field).
std::string export_deck(const std::string& scene_path);

}  // namespace foisph::deck
