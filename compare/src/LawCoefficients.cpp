#include "LawCoefficients.hpp"

#include <fstream>
#include <regex>
#include <sstream>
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
  return {name, [law](double I) { return law.mu(I); }, [law](double I) { return muI::nu(law, I); },
          [law](double I) { return muI::wellposedness(law, I); }};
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

std::map<std::string, Coefficients> read_coefficient_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot read the coefficient file");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = std::regex_replace(ss.str(), std::regex("//[^\n]*"), "");
  std::map<std::string, Coefficients> laws;
  const std::regex block("(\\w+)Coeffs\\s*\\{([^}]*)\\}"), entry("(\\w+)\\s+([-+0-9.eE]+)\\s*;");
  for (std::sregex_iterator b(text.begin(), text.end(), block), end; b != end; ++b) {
    const std::string law = (*b)[1], body = (*b)[2];
    if (coefficient_names(law).empty()) continue;
    for (std::sregex_iterator e(body.begin(), body.end(), entry); e != end; ++e)
      laws[law][(*e)[1]] = std::stod((*e)[2]);
  }
  if (laws.empty()) throw std::runtime_error(path + ": no <Law>Coeffs block of a known law");
  return laws;
}

}  // namespace rheodrum
