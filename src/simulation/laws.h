#pragma once
// The force laws, one row each. Parsing, names, the --law error message and help line, the
// README's list (checked by laws_test), the bench defaults and the test lists all come from
// kLaws; docs/extending.md says how to add one. The value of a Law is the shader's LAW_*
// specialization constant (shaders/sim_interface.h).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "shaders/sim_interface.h"

namespace sbn {

enum class Law : uint32_t {
  InverseSquare = sim_interface::LAW_INVERSE_SQUARE,  // eq. 2: w = 1/theta^2
  Cosine = sim_interface::LAW_COSINE,                 // eq. 3 on the near hemisphere: w = max(cos theta, 0)
  CosineAll = sim_interface::LAW_COSINE_ALL,          // eq. 3 over all pairs: w = cos theta (antipode-blind)
  Chord = sim_interface::LAW_CHORD,                   // the gradient of eq. 4: w / sin theta = 1 / |x_j - x_i|
};

struct LawInfo {
  Law law;
  std::string_view name;  // the --law spelling and the manifest's "law"
  std::string_view note;  // shown after the name in help texts; may be empty
  bool timed;             // measured by sbn-speed's tables (the others only in its agreement run)
};

// In LAW_* order: kLaws[k].law == Law(k).
inline constexpr std::array kLaws = {
    LawInfo{Law::InverseSquare, "inverse-square", "default", true},
    LawInfo{Law::Cosine, "cosine", "", true},
    LawInfo{Law::CosineAll, "cosine-all", "", false},
    LawInfo{Law::Chord, "chord", "eq. 4's gradient", false},
};

static_assert(kLaws.size() == sim_interface::LAW_COUNT, "one kLaws row per LAW_* id");
constexpr bool laws_in_id_order() {
  for (uint32_t k = 0; k < kLaws.size(); ++k)
    if (uint32_t(kLaws[k].law) != k) return false;
  return true;
}
static_assert(laws_in_id_order(), "kLaws[k].law must be Law(k)");

std::string_view law_name(Law law);
// Parses a kLaws name; throws std::invalid_argument listing them.
Law parse_law(std::string_view text);
// "inverse-square (default), cosine, cosine-all, chord (eq. 4's gradient)": the help line.
std::string law_help();
// "inverse-square|cosine|cosine-all|chord": the README's and usage lines' form.
std::string law_choices();

}  // namespace sbn
