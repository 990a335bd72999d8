#pragma once
// The equations of state foisph offers, as value types chosen once per
// material through a variant (never a virtual call inside a particle loop).
#include <variant>

#include "eos/mie_gruneisen.h"
#include "eos/polynomial.h"
#include "eos/tabulated.h"

namespace foisph::eos {

using Eos = std::variant<MieGruneisen, Tabulated, Polynomial>;

/// Whether an EOS keeps per-particle history (the tabulated peak strain).
inline bool has_history(const Eos& eos) { return std::holds_alternative<Tabulated>(eos); }

}  // namespace foisph::eos
