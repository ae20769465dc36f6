// Drift guard: the committed toe model is exactly what the tool makes of the
// committed flat model with the defaults, and the tool leaves every other
// element of the file as it was.
#include <gtest/gtest.h>

#include <tinyxml2.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "hallux/toes/toe_split.hpp"

namespace {

const std::string kModels = std::string(HALLUX_SOURCE_DIR) + "/plant/models/";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Top-level elements by "tag name", printed compactly.
std::map<std::string, std::string> top_level(const std::string& text) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.Parse(text.c_str()), tinyxml2::XML_SUCCESS);
  std::map<std::string, std::string> out;
  for (const auto* e = doc.RootElement()->FirstChildElement(); e; e = e->NextSiblingElement()) {
    tinyxml2::XMLPrinter p(nullptr, true);
    e->Accept(&p);
    out[std::string(e->Name()) + " " + (e->Attribute("name") ? e->Attribute("name") : "")] = p.CStr();
  }
  return out;
}

}  // namespace

TEST(ToesDrift, CommittedToeModelIsTheToolsOutput) {
  const std::string expected = hallux::toes::add_toes_to_file(kModels + "atlas_v3_flat.urdf", {});
  const std::string committed = read_file(kModels + "atlas_v3_toe.urdf");
  EXPECT_TRUE(committed == expected)
      << "plant/models/atlas_v3_toe.urdf is stale; regenerate it with\n"
         "  hallux-add-toes --in plant/models/atlas_v3_flat.urdf --out plant/models/atlas_v3_toe.urdf";
}

TEST(ToesDrift, EverythingButTheFeetIsUnchanged) {
  const auto flat = top_level(read_file(kModels + "atlas_v3_flat.urdf"));
  const auto toes = top_level(read_file(kModels + "atlas_v3_toe.urdf"));
  for (const auto& [key, text] : flat) {
    if (key == "link l_foot" || key == "link r_foot") continue;
    const auto it = toes.find(key);
    ASSERT_NE(it, toes.end()) << key << " missing from the toe model";
    EXPECT_EQ(it->second, text) << key << " changed";
  }
  EXPECT_EQ(toes.size(), flat.size() + 4);  // 2 toe links + 2 toe joints
}

// Re-running on the output must not add a second pair of toes.
TEST(ToesDrift, ToeModelIsRejectedAsInput) {
  try {
    hallux::toes::add_toes_to_file(kModels + "atlas_v3_toe.urdf", {});
    FAIL() << "no error";
  } catch (const hallux::toes::ToeError& e) {
    EXPECT_NE(std::string(e.what()).find("already"), std::string::npos) << e.what();
  }
}
