// Survey sites: LAS files written here by hand from the ASPRS specification (LAS 1.4 R15), the two real files that
// another writer made (PDAL's test data, test/data/real/README.md), their gridding, and the files the reader refuses.
#include "scene_files.hpp"

#include <autoland/scenes/survey.hpp>

namespace autoland::scenes {
namespace {

using namespace test;

struct HandPoint {
  std::int32_t X = 0, Y = 0, Z = 0;  // record integers: coordinate = X * scale + offset
  std::uint8_t cls = 2;
  std::array<std::uint16_t, 3> rgb{};
  std::uint8_t ret = 1, returns = 1;
  bool withheld = false;
};

struct HandLas {
  int minor = 2, format = 3;
  Eigen::Vector3d scale{0.01, 0.01, 0.01}, offset{1000.0, 2000.0, 0.0};
  std::vector<HandPoint> points;
  std::vector<std::tuple<std::string, int, std::string>> vlrs;  // user id, record id, data
  int record_length = 0;  // 0: the format's own
  std::int64_t claimed = -1;  // -1: the true count
};

template <typename T>
void put(std::string& b, std::size_t off, T v) {
  if (b.size() < off + sizeof v) b.resize(off + sizeof v, '\0');
  std::memcpy(&b[off], &v, sizeof v);
}

// The bytes of a LAS file, field by field at the specification's offsets (little-endian).
std::string lasBytes(const HandLas& l) {
  static const std::map<int, int> sizes = {{0, 20}, {1, 28}, {2, 26}, {3, 34}, {6, 30}, {7, 36}, {8, 38}};
  const std::size_t header = l.minor >= 4 ? 375 : l.minor == 3 ? 235 : 227;
  const int len = l.record_length ? l.record_length : sizes.at(l.format);
  std::string vlr;
  for (const auto& [user, id, data] : l.vlrs) {
    std::string h(54, '\0');
    std::memcpy(&h[2], user.data(), std::min<std::size_t>(16, user.size()));
    put<std::uint16_t>(h, 18, static_cast<std::uint16_t>(id));
    put<std::uint16_t>(h, 20, static_cast<std::uint16_t>(data.size()));
    vlr += h + data;
  }
  std::string b(header, '\0');
  std::memcpy(&b[0], "LASF", 4);
  b[24] = 1;
  b[25] = static_cast<char>(l.minor);
  std::memcpy(&b[58], "autoland survey_test", 20);
  put<std::uint16_t>(b, 94, static_cast<std::uint16_t>(header));
  put<std::uint32_t>(b, 96, static_cast<std::uint32_t>(header + vlr.size()));
  put<std::uint32_t>(b, 100, static_cast<std::uint32_t>(l.vlrs.size()));
  b[104] = static_cast<char>(l.format);
  put<std::uint16_t>(b, 105, static_cast<std::uint16_t>(len));
  const std::uint64_t n = l.claimed >= 0 ? static_cast<std::uint64_t>(l.claimed) : l.points.size();
  if (l.format < 6) put<std::uint32_t>(b, 107, static_cast<std::uint32_t>(n));
  for (int a = 0; a < 3; ++a) {
    put<double>(b, 131 + 8 * a, l.scale[a]);
    put<double>(b, 155 + 8 * a, l.offset[a]);
  }
  if (l.minor >= 4) put<std::uint64_t>(b, 247, n);
  b += vlr;
  for (const HandPoint& p : l.points) {
    std::string r(static_cast<std::size_t>(len), '\0');
    put(r, 0, p.X);
    put(r, 4, p.Y);
    put(r, 8, p.Z);
    if (l.format < 6) {
      r[14] = static_cast<char>(p.ret | (p.returns << 3));
      r[15] = static_cast<char>(p.cls | (p.withheld ? 128 : 0));
    } else {
      r[14] = static_cast<char>(p.ret | (p.returns << 4));
      r[15] = static_cast<char>(p.withheld ? 4 : 0);
      r[16] = static_cast<char>(p.cls);
    }
    const int rgb = l.format == 2 ? 20 : l.format == 3 ? 28 : 30;
    if (l.format == 2 || l.format == 3 || l.format == 7 || l.format == 8) {
      for (int k = 0; k < 3; ++k) put<std::uint16_t>(r, static_cast<std::size_t>(rgb + 2 * k), p.rgb[k]);
    }
    b += r;
  }
  return b;
}

// A 10 m x 10 m site at 0.5 m spacing: ground at 0.5 m, a 4 x 4 m house 3 m high, one cell left without points.
HandLas siteLas() {
  HandLas l;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) {
      if (i == 3 && j == 15) continue;  // a hole
      HandPoint p;
      p.X = 25 + 50 * i;  // 0.25 m + 0.5 m i (scale 0.01)
      p.Y = 25 + 50 * j;
      const bool house = i >= 8 && i < 16 && j >= 8 && j < 16;
      p.Z = house ? 350 : 50;
      p.cls = house ? 6 : 2;
      p.rgb = {100, 200, 300};
      l.points.push_back(p);
    }
  }
  return l;
}

TEST(SurveyLas, AHandWrittenFileReadsFieldByField) {
  for (const auto& [minor, format] : std::vector<std::pair<int, int>>{{2, 0}, {2, 1}, {2, 2}, {2, 3}, {3, 3}, {4, 6}, {4, 7}, {4, 8}}) {
    HandLas l;
    l.minor = minor;
    l.format = format;
    HandPoint p;
    p.X = -150;
    p.Y = 275;
    p.Z = 1234;
    p.cls = 5;
    p.ret = 2;
    p.returns = 3;
    p.rgb = {65535, 256, 7};
    l.points = {p, p};
    l.points[1].withheld = true;
    const LasCloud c = parseLas(lasBytes(l), "hand.las");
    const std::string what = "LAS 1." + std::to_string(minor) + " format " + std::to_string(format);
    ASSERT_EQ(c.points.size(), 2u) << what;
    EXPECT_EQ(c.point_format, format);
    EXPECT_DOUBLE_EQ(c.points[0].x, -150 * 0.01 + 1000.0) << what;
    EXPECT_DOUBLE_EQ(c.points[0].y, 275 * 0.01 + 2000.0) << what;
    EXPECT_DOUBLE_EQ(c.points[0].z, 12.34) << what;
    EXPECT_EQ(c.points[0].classification, 5) << what;
    EXPECT_EQ(c.points[0].return_number, 2) << what;
    EXPECT_EQ(c.points[0].number_of_returns, 3) << what;
    EXPECT_FALSE(c.points[0].withheld);
    EXPECT_TRUE(c.points[1].withheld) << what;
    const bool rgb = format == 2 || format == 3 || format == 7 || format == 8;
    EXPECT_EQ(c.has_rgb, rgb) << what;
    EXPECT_EQ(c.points[0].rgb, rgb ? (std::array<std::uint16_t, 3>{65535, 256, 7}) : (std::array<std::uint16_t, 3>{})) << what;
    EXPECT_EQ(c.software, "autoland survey_test");
  }
}

// The coordinate system's unit, from GeoTIFF keys and from OGC WKT, and a geographic system refused.
TEST(SurveyLas, UnitsComeFromTheDeclaredCoordinateSystem) {
  HandLas l = siteLas();
  EXPECT_EQ(parseLas(lasBytes(l), "none.las").horizontal_unit_m, 1.0);
  std::string keys;
  for (std::uint16_t v : {1, 1, 0, 2, 3076, 0, 1, 9003, 4099, 0, 1, 9002}) keys.append(reinterpret_cast<const char*>(&v), 2);
  l.vlrs = {{"LASF_Projection", 34735, keys}};
  LasCloud c = parseLas(lasBytes(l), "keys.las");
  EXPECT_EQ(c.horizontal_unit, "US survey foot");
  EXPECT_DOUBLE_EQ(c.horizontal_unit_m, 1200.0 / 3937.0);
  EXPECT_EQ(c.vertical_unit, "foot");
  EXPECT_DOUBLE_EQ(c.vertical_unit_m, 0.3048);
  l.minor = 4;
  l.vlrs = {{"LASF_Projection", 2112,
             std::string("COMPD_CS[\"x\",PROJCS[\"NAD83 / ft\",GEOGCS[\"NAD83\",DATUM[\"D\",SPHEROID[\"GRS\",6378137,298.257]],"
                         "UNIT[\"degree\",0.0174532925199433]],PROJECTION[\"Lambert\"],UNIT[\"US survey foot\",0.304800609601219,"
                         "AUTHORITY[\"EPSG\",\"9003\"]]],VERT_CS[\"NAVD88\",VERT_DATUM[\"v\",2005],UNIT[\"metre\",1]]]") + '\0'}};
  c = parseLas(lasBytes(l), "wkt.las");
  EXPECT_EQ(c.horizontal_unit, "US survey foot");
  EXPECT_DOUBLE_EQ(c.horizontal_unit_m, 0.304800609601219);
  EXPECT_EQ(c.vertical_unit, "metre");
  // The same WKT in an extended record after the points (LAS 1.4), as writers put long ones.
  const std::string wkt = std::get<2>(l.vlrs[0]);
  l.vlrs.clear();
  std::string bytes = lasBytes(l);
  std::string evlr(60, '\0');
  std::memcpy(&evlr[2], "LASF_Projection", 15);
  put<std::uint16_t>(evlr, 18, 2112);
  put<std::uint64_t>(evlr, 20, wkt.size());
  put<std::uint64_t>(bytes, 235, bytes.size());
  put<std::uint32_t>(bytes, 243, 1);
  const std::string extended = bytes + evlr + wkt;
  EXPECT_EQ(parseLas(extended, "evlr.las").horizontal_unit, "US survey foot");
  EXPECT_THROW(parseLas(extended.substr(0, extended.size() - 5), "evlr_short.las"), IoError);  // the record cut short
  put<std::uint64_t>(bytes, 235, 400);  // inside the points
  EXPECT_THROW(parseLas(bytes + evlr + wkt, "evlr_inside.las"), IoError);
  l.vlrs = {{"LASF_Projection", 2112, "GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,298.257]],UNIT[\"degree\",0.0174]]"}};
  EXPECT_THROW(parseLas(lasBytes(l), "geographic.las"), IoError);
  l.vlrs = {{"LASF_Projection", 2112, "PROJCS[\"broken\",UNIT[\"metre\""}};
  EXPECT_THROW(parseLas(lasBytes(l), "broken.las"), IoError);
}

TEST(SurveyLas, HeadersThatLieAreRefusedWithOneLine) {
  const auto refused = [](const std::string& bytes, const std::string& says) {
    try {
      parseLas(bytes, "bad.las");
    } catch (const IoError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(says), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      EXPECT_EQ(m.rfind("bad.las: ", 0), 0u) << m;
      return;
    }
    ADD_FAILURE() << "accepted a file that " << says;
  };
  HandLas l = siteLas();
  l.claimed = static_cast<std::int64_t>(l.points.size()) + 1;
  refused(lasBytes(l), "claims 400 points, the file holds 399");
  l = siteLas();
  l.record_length = 30;  // format 3 needs 34
  refused(lasBytes(l), "point record length 30 is shorter than format 3's 34 bytes");
  l = siteLas();
  l.format = 6;  // LAS 1.2
  refused(lasBytes(l), "needs LAS 1.4");
  l = siteLas();
  l.format = 4;
  l.record_length = 57;
  refused(lasBytes(l), "point format 4");
  l = siteLas();
  std::string b = lasBytes(l);
  b[104] = static_cast<char>(3 | 0x80);
  refused(b, "compressed (LAZ");
  b = lasBytes(l);
  b[24] = 2;
  refused(b, "LAS version 2.2");
  b = lasBytes(l);
  put<double>(b, 139, 0.0);
  refused(b, "y scale factor is zero");
  put<double>(b, 139, 1.797e306);  // finite, but a record's Y times it is not
  refused(b, "coordinates are not finite in metres");
  refused(lasBytes(l).substr(0, 100), "shorter than a LAS header");
  refused("LASX" + lasBytes(l).substr(4), "no 'LASF' signature");
  l.vlrs = {{"LASF_Projection", 34735, std::string("\x01\x00\x01\x00\x00\x00\x09\x00", 8)}};
  refused(lasBytes(l), "claims 9 keys");
  l.vlrs = {{"LASF_Projection", 2112, ""}};
  b = lasBytes(l);
  put<std::uint32_t>(b, 100, 5);  // five VLRs claimed, one there
  refused(b, "runs into the point data");
}

TEST(SurveyScene, ASiteGridsToItsClassesHeightsAndFilledCells) {
  const LasCloud c = parseLas(lasBytes(siteLas()), "site.las");
  SurveyOptions o;
  o.cell_m = 0.5;
  SurveySummary s;
  const Scene scene = surveyScene(c, o, &s);
  EXPECT_EQ(s.cells_x, 20);
  EXPECT_EQ(s.cells_y, 20);
  EXPECT_EQ(s.cells_filled, 1u);
  EXPECT_EQ(s.points_used, 399u);
  EXPECT_DOUBLE_EQ(s.origin_file.x(), 1000.0);  // half a cell below the lowest point's x: the grid's corner
  EXPECT_DOUBLE_EQ(s.origin_file.z(), 0.5);
  std::map<std::string, int> kinds;
  for (const auto& obj : scene.objects()) kinds[std::string(kClasses[obj.class_id].name) + "/" + obj.kind] += 1;
  EXPECT_EQ(kinds, (std::map<std::string, int>{{"Houses/survey", 1}, {"Terrain/survey", 1}, {"Terrain/survey_filled", 1}}));
  const Eigen::AlignedBox3f b = scene.bounds();
  EXPECT_NEAR(b.min().z(), 0.0f, 1e-6);
  EXPECT_NEAR(b.max().z(), 3.0f, 1e-6);
  const Eigen::AlignedBox3f house = scene.bounds(SemanticClass::kHouses);
  EXPECT_NEAR(house.max().z(), 3.0f, 1e-6);
  EXPECT_GT(house.min().x(), 3.0f);  // about x 4 to 8 of the local frame (0.5 m cells from x = 1000.25)
  EXPECT_LT(house.max().x(), 8.5f);
  for (std::uint32_t t = 0; t < scene.triangleCount(); ++t) {  // counter-clockwise from above: normals up
    const auto& tri = scene.triangles()[t];
    const Eigen::Vector3f n = (scene.vertices()[tri[1]] - scene.vertices()[tri[0]]).cross(scene.vertices()[tri[2]] - scene.vertices()[tri[0]]);
    EXPECT_GT(n.z(), 0.0f);
  }
  // A window: the house's corner only; a window without points; a cell out of range.
  o.window = std::array<double, 3>{1004.0, 2004.0, 2.0};
  const Scene corner = surveyScene(c, o, &s);
  EXPECT_EQ(s.cells_x, 4);
  EXPECT_EQ(corner.objects().size(), 1u);
  o.window = std::array<double, 3>{5000.0, 5000.0, 10.0};
  EXPECT_THROW(surveyScene(c, o), IoError);
  o.window.reset();
  for (const double bad : {0.0, -1.0, 1e9, std::numeric_limits<double>::quiet_NaN()}) {
    o.cell_m = bad;
    EXPECT_THROW(surveyScene(c, o), std::invalid_argument) << bad;
  }
  o.cell_m.reset();  // chosen from the density: 0.5 m points fill 0.5 m cells
  surveyScene(c, o, &s);
  EXPECT_EQ(s.cell_m, 0.5);
  o.max_cells = 100;  // 20 x 20 and 11 x 11 cells do not fit: the density's choice takes the first that does (2 m: 6 x 6)
  surveyScene(c, o, &s);
  EXPECT_EQ(s.cell_m, 2.0);
  o.cell_m = 0.5;  // a given cell that does not fit is refused
  EXPECT_THROW(surveyScene(c, o), std::invalid_argument);
}

// The points' colours become the surface's texture: a texel a cell, north up, the highest point's colour (16-bit
// values scaled to 8; 8-bit values in the 16-bit fields kept), the hole its neighbours' mean.
TEST(SurveyScene, ThePointsColoursAreTheSurfacesTexture) {
  HandLas l = siteLas();
  for (HandPoint& p : l.points) {
    const bool house = p.cls == 6;
    p.rgb = house ? std::array<std::uint16_t, 3>{65535, 0, 0} : std::array<std::uint16_t, 3>{0, 0, 32896};  // red roof, blue ground
  }
  SurveyOptions o;
  o.cell_m = 0.5;
  const Scene scene = surveyScene(parseLas(lasBytes(l), "site.las"), o);
  ASSERT_EQ(scene.textures().size(), 1u);
  const cv::Mat& t = scene.textures()[0].image;
  EXPECT_TRUE(scene.textures()[0].detail);
  ASSERT_EQ(t.cols, 20);
  ASSERT_EQ(t.rows, 20);
  // Cell (i, j) is texel (row 19 - j, column i); BGR.
  EXPECT_EQ(t.at<cv::Vec3b>(19 - 10, 10), cv::Vec3b(0, 0, 255));  // the house
  EXPECT_EQ(t.at<cv::Vec3b>(19 - 2, 2), cv::Vec3b(128, 0, 0));    // the ground
  EXPECT_EQ(t.at<cv::Vec3b>(19 - 15, 3), cv::Vec3b(128, 0, 0));   // the hole, from its ground neighbours
  for (const SceneObject& obj : scene.objects()) EXPECT_EQ(obj.texture, 0);
  ASSERT_EQ(scene.uv().size(), scene.vertices().size());
  for (std::size_t v = 0; v < scene.vertices().size(); ++v) {  // each vertex at its cell's texel centre
    EXPECT_NEAR(scene.uv()[v].x(), scene.vertices()[v].x() / 10.0f, 1e-6);
    EXPECT_NEAR(scene.uv()[v].y(), scene.vertices()[v].y() / 10.0f, 1e-6);
  }
  // 8-bit values in the 16-bit fields, as many writers store them, are kept as they are.
  for (HandPoint& p : l.points) p.rgb = {10, 20, 30};
  const Scene small = surveyScene(parseLas(lasBytes(l), "site.las"), o);
  EXPECT_EQ(small.textures()[0].image.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));
  // A format without colours has no texture: each class's own look.
  l.format = 1;
  EXPECT_TRUE(surveyScene(parseLas(lasBytes(l), "site.las"), o).textures().empty());
}

TEST(SurveyScene, ClassCodesMapAndAnUnmappedCodeIsAnError) {
  HandLas l = siteLas();
  l.minor = 4;
  l.format = 6;  // eight bits of class (formats 0 to 5 have five)
  l.points[0].cls = 64;  // a user code
  l.points[1].cls = 7;   // noise: dropped
  const LasCloud c = parseLas(lasBytes(l), "codes.las");
  SurveyOptions o;
  o.cell_m = 0.5;
  EXPECT_THROW(surveyScene(c, o), IoError);
  const fs::path dir = scratch("survey_codes");
  fs::create_directories(dir);
  writeFileAtomic(dir / "map.json", std::string(R"({"codes": {"64": "Rocks", "6": "Rocks"}})"));
  o.classes_json = dir / "map.json";
  SurveySummary s;
  const Scene scene = surveyScene(c, o, &s);
  EXPECT_EQ(s.points_used, 398u);
  EXPECT_FALSE(scene.bounds(SemanticClass::kRocks).isEmpty());
  EXPECT_TRUE(scene.bounds(SemanticClass::kHouses).isEmpty());
  writeFileAtomic(dir / "bad.json", std::string(R"({"codes": {"64": "Lava"}})"));
  o.classes_json = dir / "bad.json";
  EXPECT_THROW(surveyScene(c, o), IoError);
}

// Files another program wrote (PDAL 2.7.1; LASzip DLL 3.4): counts and classes as their README lists them, the
// US survey foot of 4_6_crop.las's GeoTIFF keys.
TEST(SurveyLas, TheRealFilesReadAsTheirHeadersSay) {
  const fs::path dir = AUTOLAND_REAL_DATA_DIR;
  const LasCloud w = readLas(dir / "warsaw_small.las");
  EXPECT_EQ(w.points.size(), 3000u);
  EXPECT_EQ(w.point_format, 3);
  std::map<int, int> classes;
  for (const auto& p : w.points) ++classes[p.classification];
  EXPECT_EQ(classes, (std::map<int, int>{{0, 433}, {2, 1381}, {3, 257}, {4, 27}, {5, 902}}));
  EXPECT_EQ(w.horizontal_unit_m, 1.0);  // its WKT record is empty
  for (const auto& p : w.points) {
    EXPECT_GE(p.x, w.header_min.x() - 0.005);
    EXPECT_LE(p.z, w.header_max.z() + 0.005);
  }
  const LasCloud f = readLas(dir / "4_6_crop.las");
  EXPECT_EQ(f.points.size(), 23875u);
  EXPECT_EQ(f.horizontal_unit, "US survey foot");
  EXPECT_EQ(f.vertical_unit, "US survey foot");
  SurveySummary s;
  const Scene scene = surveyScene(f, SurveyOptions{}, &s);
  const Eigen::AlignedBox3f b = scene.bounds();
  EXPECT_NEAR(b.max().x() - b.min().x(), 200.0 * 1200.0 / 3937.0, 2.0 * s.cell_m);  // 200 ft, in metres
}

}  // namespace
}  // namespace autoland::scenes
