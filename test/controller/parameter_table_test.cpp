// The controller's parameter table: config files with sections, command-line
// assignments, and one clear error for every kind of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>

#include "hallux/controller/parameter_table.hpp"

namespace hallux::controller {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterTable, SectionsPrefixTheKeysAfterThem) {
  ControllerParameters p;
  ParameterTable table(p);
  table.read_file(write_file("sections.cfg",
                             "# a comment\nmu = 0.6\n[walking]\nk_icp = 2.75   # trailing comment\n"
                             "hold_height = true\n[knee]\nweight = 3\n"));
  EXPECT_DOUBLE_EQ(p.core.mu, 0.6);
  EXPECT_DOUBLE_EQ(p.balance.walking.k_icp, 2.75);
  EXPECT_TRUE(p.balance.walking.hold_height);
  EXPECT_DOUBLE_EQ(p.knee.weight, 3.0);
  EXPECT_DOUBLE_EQ(p.balance.standing.k_icp, ControllerParameters{}.balance.standing.k_icp);
}

TEST(ParameterTable, AssignmentsSetOneParameter) {
  ControllerParameters p;
  ParameterTable table(p);
  table.set_assignment("standing.k_icp=1.5");
  table.set_assignment("qp_max_iterations = 50");
  table.set_assignment("toe_off.enabled=false");
  table.set_assignment("chest_link=mtorso");
  EXPECT_DOUBLE_EQ(p.balance.standing.k_icp, 1.5);
  EXPECT_EQ(p.core.qp_max_iterations, 50);
  EXPECT_FALSE(p.toe_off.enabled);
  EXPECT_EQ(p.chest_link, "mtorso");
}

TEST(ParameterTable, WrittenParametersReadBackExactly) {
  ControllerParameters a;
  a.balance.walking.k_icp = 2.5 * (1.0 + 1e-9);  // needs all 17 digits
  a.feet.swing.kp = 123.456;
  a.toe_off.enabled = false;
  std::ostringstream text;
  ParameterTable(a).write(text);
  ControllerParameters b;
  ParameterTable table_b(b);
  table_b.read_file(write_file("roundtrip.cfg", text.str()));
  ParameterTable table_a(a);
  ASSERT_EQ(table_a.entries().size(), table_b.entries().size());
  for (size_t i = 0; i < table_a.entries().size(); ++i)
    EXPECT_EQ(table_a.value_text(table_a.entries()[i]), table_b.value_text(table_b.entries()[i]))
        << table_a.entries()[i].key;
  EXPECT_EQ(a.balance.walking.k_icp, b.balance.walking.k_icp);
}

TEST(ParameterTable, BadInputNamesTheKeyAndTheLine) {
  ControllerParameters p;
  ParameterTable table(p);
  EXPECT_NE(error_of([&] { table.set("no_such_key", "1"); }).find("unknown controller parameter 'no_such_key'"),
            std::string::npos);
  for (const char* bad : {"nan", "inf", "-inf", "1.5x", "", "abc"})
    EXPECT_NE(error_of([&] { table.set("walking.k_icp", bad); }).find("walking.k_icp"), std::string::npos) << bad;
  EXPECT_NE(error_of([&] { table.set("w_rho", "-1"); }).find("outside"), std::string::npos);
  EXPECT_NE(error_of([&] { table.set("qp_max_iterations", "2.5"); }).find("whole number"), std::string::npos);
  EXPECT_NE(error_of([&] { table.set("toe_off.enabled", "maybe"); }).find("true or false"), std::string::npos);
  EXPECT_NE(error_of([&] { table.set_assignment("k_icp"); }).find("KEY=VALUE"), std::string::npos);
  const std::string path = write_file("bad.cfg", "mu = 0.6\n[walking]\nk_icp = fast\n");
  EXPECT_NE(error_of([&] { table.read_file(path); }).find(path + ":3: walking.k_icp"), std::string::npos);
  const std::string path2 = write_file("bad2.cfg", "[walking\n");
  EXPECT_NE(error_of([&] { table.read_file(path2); }).find(path2 + ":1: expected [section]"), std::string::npos);
  EXPECT_NE(error_of([&] { table.read_file("/no/such/file.cfg"); }).find("cannot open"), std::string::npos);
  EXPECT_DOUBLE_EQ(p.core.mu, 0.6);  // the lines before the bad one were applied
}

TEST(ParameterTable, EveryKeyIsUniqueAndDocumented) {
  ControllerParameters p;
  ParameterTable table(p);
  std::set<std::string> keys;
  for (const ParameterTable::Entry& e : table.entries()) {
    EXPECT_TRUE(keys.insert(e.key).second) << "duplicate key " << e.key;
    EXPECT_FALSE(e.help.empty()) << e.key;
  }
  EXPECT_GT(keys.size(), 60u);
}

}  // namespace
}  // namespace hallux::controller
