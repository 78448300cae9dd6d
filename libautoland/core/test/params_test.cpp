// The typed parameter tables: listing, setting by name with type checks, range checks, nesting.
#include <autoland/base/one_line.hpp>
#include <autoland/base/params.hpp>
#include <autoland/core/mittal_detector.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace autoland {
namespace {

// What the program prints: a name quoted from a file cannot split the line (nor move the terminal's cursor), and
// UTF-8 in a path stays as it is.
TEST(OneLine, TextQuotedFromAFileStaysOnTheLine) {
  EXPECT_EQ(oneLine("bad pattern 'ro\n(x' (Mismatched)"), "bad pattern 'ro (x' (Mismatched)");
  EXPECT_EQ(oneLine("a\r\tb\x1b[2Jc\x7f"), "a  b?[2Jc?");
  EXPECT_EQ(oneLine("/data/\xc3\xa9t\xc3\xa9/scene.ply"), "/data/\xc3\xa9t\xc3\xa9/scene.ply");
  EXPECT_EQ(oneLine(""), "");
}

struct Inner {
  double radius_m = 1.0;
  static const ParamTable<Inner>& table() {
    static const ParamTable<Inner> t = {{"radius_m", "m", 0, 10, "a radius", [](Inner& p) -> ParamRef { return &p.radius_m; }}};
    return t;
  }
};

struct Outer {
  int count = 3;
  bool on = false;
  std::vector<double> angles = {1, 2};
  Inner inner;
  static const ParamTable<Outer>& table() {
    static const ParamTable<Outer> t = [] {
      ParamTable<Outer> t = {
          {"count", "", 1, 100, "a count", [](Outer& p) -> ParamRef { return &p.count; }},
          {"on", "", 0, 1, "a switch", [](Outer& p) -> ParamRef { return &p.on; }},
          {"angles", "deg", 0, 90, "a list", [](Outer& p) -> ParamRef { return &p.angles; }},
      };
      appendParams<Outer, Inner>(t, Inner::table(), [](Outer& p) -> Inner& { return p.inner; });
      return t;
    }();
    return t;
  }
};

TEST(Params, ListsScalarsInTableOrderAndSetsNested) {
  Outer o;
  setParam(o, Outer::table(), "radius_m", 2.5, "test");
  EXPECT_EQ(o.inner.radius_m, 2.5);
  const ParamList l = listParams(o, Outer::table());
  ASSERT_EQ(l.size(), 3u);  // the list is left out
  EXPECT_EQ(l[0].first, "count");
  EXPECT_EQ(l[1].first, "on");
  EXPECT_EQ(l[2].first, "radius_m");
  EXPECT_EQ(l[2].second, 2.5);
}

TEST(Params, TypesAreChecked) {
  Outer o;
  EXPECT_THROW(setParam(o, Outer::table(), "count", 2.5, "test"), std::invalid_argument);  // not whole
  EXPECT_THROW(setParam(o, Outer::table(), "on", 0.5, "test"), std::invalid_argument);     // not 0 or 1
  EXPECT_THROW(setParam(o, Outer::table(), "angles", 1.0, "test"), std::invalid_argument);  // a list
  EXPECT_THROW(setParam(o, Outer::table(), "count", std::nan(""), "test"), std::invalid_argument);
  EXPECT_THROW(setParam(o, Outer::table(), "wings", 1.0, "test"), std::invalid_argument);
  setParamText(o, Outer::table(), "on", "true", "test");
  EXPECT_TRUE(o.on);
  setParamText(o, Outer::table(), "angles", "10,20,30", "test");
  EXPECT_EQ(o.angles, (std::vector<double>{10, 20, 30}));
  EXPECT_THROW(setParamText(o, Outer::table(), "angles", "10,x", "test"), std::invalid_argument);
  EXPECT_THROW(setParamText(o, Outer::table(), "count", "7 apples", "test"), std::invalid_argument);
}

TEST(Params, RangesComeFromTheTable) {
  Outer o;
  checkParams(o, Outer::table(), "test");
  o.angles = {10, 95};
  EXPECT_THROW(checkParams(o, Outer::table(), "test"), std::invalid_argument);
  o.angles = {10};
  o.inner.radius_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(checkParams(o, Outer::table(), "test"), std::invalid_argument);
  try {
    setParam(o, Outer::table(), "wings", 1.0, "Who");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Who: unknown parameter 'wings' (known: count, on, angles, radius_m)"), std::string::npos) << e.what();
  }
}

TEST(Params, MittalTableCoversEveryMemberOnce) {
  const MittalParams p = MittalParams::sim();
  const ParamList l = p.list();
  EXPECT_EQ(l.size(), 26u);
  std::set<std::string> names;
  for (const auto& [n, v] : l) EXPECT_TRUE(names.insert(n).second) << n;
  // Every listed value sets back to itself (round trip through the table).
  MittalParams q = MittalParams::real();
  for (const auto& [n, v] : l) q.set(n, v);
  EXPECT_EQ(q.list(), l);
  const auto docs = paramDocs(p, MittalParams::table());
  for (const auto& d : docs) EXPECT_FALSE(d.doc.empty()) << d.name;
  EXPECT_EQ(docs[12].type, "boolean");  // border_is_edge
  EXPECT_EQ(docs[13].type, "integer");  // normal_window_px
}

}  // namespace
}  // namespace autoland
