// The end of the DEM analysis chain on a small drum: dem run → dem homogenise → compare fit →
// compare/figures, checking every file promised. The small drum's few valid bins all creep
// (I ≪ I₀), so whether the data determine the Jop law (3 parameters) depends on the run's
// trajectory — chaotic, so on the last bits of the engine's arithmetic: each law must be either
// fitted or reported as not fitted, the same way in the log and in fits.json, and everything is
// drawn either way.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {
int sh(const std::string& cmd, std::string* out = nullptr) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf;
  std::string text;
  while (std::fgets(buf.data(), buf.size(), p)) text += buf.data();
  const int status = pclose(p);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
}  // namespace

TEST(Figures, SmallDrumProducesEveryPromisedFile) {
  const fs::path dir = fs::temp_directory_path() / "rheodrum-test-figures";
  fs::remove_all(dir);
  const std::string d = dir.string(), src = RHEODRUM_SOURCE_DIR;
  std::string out;
  ASSERT_EQ(sh(std::string(DEM_EXECUTABLE) + " run " + src + "/cases/drum-d60/dem.toml --out " + d +
                   "/run --quiet --set drum.diameter=0.075 --set drum.length=0.012 --set initial.settle_time=0.1"
                   " --set run.spinup_time=0.1 --set run.spinup_revolutions=0 --set run.spinup_until_steady=false"
                   " --set run.snapshots=4 --set run.sample_revolutions=0 --set run.sample_interval=500",
               &out),
            0)
      << out;
  ASSERT_EQ(sh(std::string(DEM_EXECUTABLE) + " homogenise " + d + "/run -o " + d + "/dem.h5", &out), 0) << out;
  ASSERT_EQ(sh(std::string(COMPARE_EXECUTABLE) + " fit " + d + "/dem.h5 -o " + d, &out), 0) << out;
  const std::string json = slurp(d + "/fits.json");
  bool any_not_fitted = false;
  for (const std::string law : {"JopMuI", "daCruzMuI", "logLinearMuI"}) {
    const bool fitted = json.find("\"" + law + "\": {\"parameters\"") != std::string::npos;
    const bool refused = json.find("\"" + law + "\": {\"error\"") != std::string::npos;
    EXPECT_NE(fitted, refused) << law << " must be either fitted or reported:\n" << json;
    EXPECT_EQ(refused, out.find(law + ": not fitted") != std::string::npos) << law << ":\n" << out;
    any_not_fitted = any_not_fitted || refused;
  }
  EXPECT_NE(json.find("\"daCruzMuI\": {\"parameters\""), std::string::npos) << json;  // 2 parameters: always determined here
  EXPECT_NE(slurp(d + "/muIFits").find("daCruzMuICoeffs"), std::string::npos);
  // 4 snapshots make fewer than 4 blocks: no statistical errors, so no error-weighted fit.
  std::string weighted;
  EXPECT_NE(sh(std::string(COMPARE_EXECUTABLE) + " fit " + d + "/dem.h5 -o " + d + "/w --weight error", &weighted), 0);
  EXPECT_NE(weighted.find("mu_err"), std::string::npos) << weighted;

  ASSERT_EQ(sh("/usr/bin/python3 " + src + "/compare/figures " + d + "/dem.h5 " + d + "/fits.json -o " + d + "/fig", &out), 0)
      << out;
  const std::string manifest = slurp(d + "/fig/manifest.json");
  const std::regex file("\"([^\"]+\\.(png|html))\"");
  std::size_t files = 0;
  for (auto it = std::sregex_iterator(manifest.begin(), manifest.end(), file); it != std::sregex_iterator(); ++it) {
    const fs::path f = dir / "fig" / (*it)[1].str();
    EXPECT_TRUE(fs::exists(f)) << f;
    if (fs::exists(f)) {
      EXPECT_GT(fs::file_size(f), 1000u) << f;
    }
    ++files;
  }
  // Per run: 4 maps and a histogram; then the wall, the stacked histograms, θ(I), collinearity, φ(I), μ(I), index.
  EXPECT_EQ(files, 12u) << manifest;
  for (const char* name : {"map_kinetic_contact_rpm22.1.png", "map_divergence_rpm22.1.png", "map_compressibility_rpm22.1.png",
                           "map_theta_rpm22.1.png", "hist_theta_rpm22.1.png", "wall.png", "hist_theta_all.png", "theta_vs_I.png",
                           "collinearity.png", "phi_vs_I.png", "mu_vs_I.png", "index.html"})
    EXPECT_TRUE(fs::exists(dir / "fig" / name)) << name;
  EXPECT_EQ(slurp(d + "/fig/index.html").find("not fitted") != std::string::npos, any_not_fitted);
  EXPECT_NE(slurp(d + "/fig/index.html").find("<h2>The drum wall</h2>"), std::string::npos);
}

TEST(Figures, CompareFitRefusesWhatItCannotFit) {
  std::string out;
  EXPECT_NE(sh(std::string(COMPARE_EXECUTABLE) + " fit /nonexistent/dem.h5", &out), 0);
  EXPECT_NE(out.find("/nonexistent/dem.h5"), std::string::npos) << out;
}
