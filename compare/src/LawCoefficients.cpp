#include "LawCoefficients.hpp"

#include <stdexcept>

#include "MuILaws.hpp"

namespace rheodrum {

const std::vector<std::string>& coefficient_names(const std::string& law) {
  static const std::map<std::string, std::vector<std::string>> names = {
      {"JopMuI", {"mu1", "mu2", "I0"}},
      {"daCruzMuI", {"muMin", "b"}},
      {"logLinearMuI", {"c", "d", "e"}},
      {"BarkerGrayMuI", {"mu1", "mu2", "I0", "muInf", "alpha"}},
  };
  static const std::vector<std::string> none;
  const auto it = names.find(law);
  return it == names.end() ? none : it->second;
}

namespace {
template <class Law>
RuntimeLaw wrap(const std::string& name, const Law& law) {
  return {name, [law](double I) { return law.mu(I); }, [law](double I) { return muI::wellposedness(law, I); }};
}
}  // namespace

RuntimeLaw make_law(const std::string& law, const Coefficients& c) {
  if (coefficient_names(law).empty()) throw std::runtime_error("unknown friction law '" + law + "'");
  auto at = [&](const std::string& k) {
    const auto it = c.find(k);
    if (it == c.end()) throw std::runtime_error(law + "Coeffs: no entry '" + k + "'");
    return it->second;
  };
  if (law == "JopMuI") return wrap(law, muI::JopLaw{at("mu1"), at("mu2"), at("I0")});
  if (law == "daCruzMuI") return wrap(law, muI::DaCruzLaw{at("muMin"), at("b")});
  if (law == "logLinearMuI") return wrap(law, muI::LogLinearLaw{at("c"), at("d"), at("e")});
  return wrap(law, muI::BarkerGrayLaw::make(at("mu1"), at("mu2"), at("I0"), at("muInf"), at("alpha")));
}

}  // namespace rheodrum
