#include "LawCoefficients.hpp"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "MuILaws.hpp"

namespace rheodrum {

namespace {
template <class Law>
RuntimeLaw wrap(const Law& law) {
  return {Law::name(), [law](double I) { return law.mu(I); }, [law](double I) { return muI::nu(law, I); },
          [law](double I) { return muI::wellposedness(law, I); }};
}
RuntimeLaw wrap(const muI::NonlocalFluidityLaw& law) {
  RuntimeLaw r = wrap<muI::NonlocalFluidityLaw>(law);
  r.bounded_short_waves = law.A > 0;
  return r;
}

// What compare needs of each law a continuum runs, from the law's own definition.
struct KnownLaw {
  std::vector<std::string> coefficients;
  std::function<RuntimeLaw(const double*)> make;
};
template <class Law>
std::pair<const std::string, KnownLaw> known() {
  KnownLaw k;
  for (std::size_t q = 0; q < Law::coefficients; ++q) k.coefficients.push_back(Law::coefficient(q));
  k.make = [](const double* c) { return wrap(Law::from(c)); };
  return {Law::name(), k};
}
const std::map<std::string, KnownLaw>& known_laws() {
  static const std::map<std::string, KnownLaw> laws = {known<muI::JopLaw>(), known<muI::DaCruzLaw>(),
                                                       known<muI::LogLinearLaw>(), known<muI::BarkerGrayLaw>(),
                                                       known<muI::NonlocalFluidityLaw>()};
  return laws;
}
}  // namespace

const std::vector<std::string>& coefficient_names(const std::string& law) {
  static const std::vector<std::string> none;
  const auto it = known_laws().find(law);
  return it == known_laws().end() ? none : it->second.coefficients;
}

std::vector<double> coefficient_values(const std::string& law, const Coefficients& c) {
  const auto it = known_laws().find(law);
  if (it == known_laws().end()) throw std::runtime_error("unknown friction law '" + law + "'");
  std::vector<double> values;
  for (const std::string& k : it->second.coefficients) {
    const auto v = c.find(k);
    if (v == c.end()) throw std::runtime_error(law + "Coeffs: no entry '" + k + "'");
    values.push_back(v->second);
  }
  return values;
}

RuntimeLaw make_law(const std::string& law, const Coefficients& c) {
  return known_laws().at(law).make(coefficient_values(law, c).data());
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
