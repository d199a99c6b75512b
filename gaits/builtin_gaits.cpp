#include "gaits/builtin_gaits_data.h"
#include "gaits/gait_curves.h"

#include <stdexcept>

namespace mrknee::gaits {

const GaitCurves& builtinGait(const std::string& name) {
    for (const GaitCurves& g : detail::builtinGaitTable())
        if (g.name == name) return g;
    std::string valid;
    for (const std::string& n : builtinGaitNames()) valid += (valid.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown gait '" + name + "'; built-in gaits are: " + valid);
}

std::vector<std::string> builtinGaitNames() {
    std::vector<std::string> names;
    for (const GaitCurves& g : detail::builtinGaitTable()) names.push_back(g.name);
    return names;
}

std::vector<std::reference_wrapper<const GaitCurves>> builtinGaits() {
    const std::vector<GaitCurves>& t = detail::builtinGaitTable();
    return {t.begin(), t.end()};
}

}  // namespace mrknee::gaits
