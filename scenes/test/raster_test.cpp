// Elevation rasters as survey sites, written by GDAL's own tools (gdal_translate, gdal_create; Debian's gdal-bin) from
// grids written here by hand: heights, nodata, units, an orthophoto's colours, a class raster, and what is refused.
#include "scene_files.hpp"

#include <autoland/scenes/survey.hpp>

#include <opencv2/imgcodecs.hpp>

#include <cstdlib>

namespace autoland::scenes {
namespace {

using namespace test;

// Runs one of GDAL's tools in dir; the test fails with its output when it does not succeed.
void gdal(const fs::path& dir, const std::string& command) {
  const std::string line = "cd '" + dir.string() + "' && " + command + " > gdal.log 2>&1";
  ASSERT_EQ(std::system(line.c_str()), 0) << command << " (GDAL's tools: Debian's gdal-bin, scripts/install-deps.sh --tests): "
                                          << readTextFile(dir / "gdal.log");
}

// A 6 x 5 grid of 0.5 m cells from (1000, 2000): ground at 10 m, a 2 x 2 roof 3 m higher, one nodata cell.
std::string asciiGrid(const std::string& nodata_cell, const std::string& roof, const std::string& ground) {
  std::string g = "ncols 6\nnrows 5\nxllcorner 1000\nyllcorner 2000\ncellsize 0.5\nNODATA_value -9999\n";
  for (int row = 0; row < 5; ++row) {
    for (int col = 0; col < 6; ++col) {
      const bool is_roof = (row == 1 || row == 2) && (col == 3 || col == 4);
      g += (row == 3 && col == 1 ? nodata_cell : is_roof ? roof : ground) + (col == 5 ? "\n" : " ");
    }
  }
  return g;
}

TEST(SurveyRaster, AGeoTiffWrittenByGdalGridsToItsHeightsColoursAndClasses) {
  const fs::path dir = scratch("raster");
  fs::create_directories(dir);
  writeFileAtomic(dir / "dsm.asc", asciiGrid("-9999", "13", "10"));
  writeFileAtomic(dir / "classes.asc", asciiGrid("2", "6", "2"));
  gdal(dir, "gdal_translate -q -of GTiff -a_srs EPSG:32633 dsm.asc dsm.tif");
  gdal(dir, "gdal_translate -q -of GTiff -a_srs EPSG:32633 -ot Byte classes.asc classes.tif");
  gdal(dir, "gdal_create -q -of GTiff -outsize 12 10 -bands 3 -burn 200 -burn 100 -burn 50 -ot Byte -a_srs EPSG:32633 "
            "-a_ullr 1000 2002.5 1003 2000 ortho.tif");
  SurveyOptions o;
  o.ortho = dir / "ortho.tif";
  o.class_raster = dir / "classes.tif";
  SurveySummary s;
  const Scene scene = importSurvey(dir / "dsm.tif", o, &s);
  EXPECT_EQ(s.cell_m, 0.5);  // the raster's own cell
  EXPECT_EQ(s.cells_x, 6);
  EXPECT_EQ(s.cells_y, 5);
  EXPECT_EQ(s.points_used, 29u);
  EXPECT_EQ(s.cells_filled, 1u);  // the nodata cell
  EXPECT_NE(s.format.find("GTiff elevation raster"), std::string::npos) << s.format;
  EXPECT_EQ(s.units, "metre");
  EXPECT_NEAR(scene.bounds().max().z() - scene.bounds().min().z(), 3.0f, 1e-5);
  const Eigen::AlignedBox3f roof = scene.bounds(SemanticClass::kHouses);
  ASSERT_FALSE(roof.isEmpty());
  EXPECT_NEAR(roof.max().z(), 3.0f, 1e-5);
  ASSERT_EQ(scene.textures().size(), 1u);
  EXPECT_EQ(scene.textures()[0].image.at<cv::Vec3b>(2, 2), cv::Vec3b(50, 100, 200));  // the orthophoto's colour, BGR
  // Without the class raster every cell is ground: the truth judges the shape alone.
  o.class_raster.clear();
  EXPECT_TRUE(importSurvey(dir / "dsm.tif", o).bounds(SemanticClass::kHouses).isEmpty());
}

TEST(SurveyRaster, FeetComeFromTheCoordinateSystemAndTheBandsUnit) {
  const fs::path dir = scratch("raster_feet");
  fs::create_directories(dir);
  writeFileAtomic(dir / "dsm.asc", asciiGrid("10", "13", "10"));
  gdal(dir, "gdal_translate -q -of GTiff -a_srs EPSG:2903 dsm.asc feet.tif");  // US survey feet, heights in its unit
  SurveySummary s;
  const Scene feet = importSurvey(dir / "feet.tif", SurveyOptions{}, &s);
  EXPECT_EQ(s.units, "US survey foot");
  const double ft = 1200.0 / 3937.0;
  EXPECT_NEAR(s.cell_m, 0.5 * ft, 1e-9);
  EXPECT_NEAR(feet.bounds().max().z() - feet.bounds().min().z(), 3.0 * ft, 1e-5);
  gdal(dir, "gdal_translate -q -of GTiff -a_srs EPSG:2903 dsm.asc metres_up.tif && gdal_edit.py -units m metres_up.tif");
  const Scene up = importSurvey(dir / "metres_up.tif", SurveyOptions{});
  EXPECT_NEAR(up.bounds().max().z() - up.bounds().min().z(), 3.0, 1e-5);  // the band says metres
}

TEST(SurveyRaster, RastersThatCannotBePlacedAreRefusedWithOneLine) {
  const fs::path dir = scratch("raster_bad");
  fs::create_directories(dir);
  const auto refused = [&](const fs::path& file, const SurveyOptions& o, const std::string& words) {
    try {
      importSurvey(file, o);
      ADD_FAILURE() << file << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  };
  cv::Mat heights(5, 6, CV_16UC1, cv::Scalar(1000));
  ASSERT_TRUE(cv::imwrite((dir / "plain.png").string(), heights));
  refused(dir / "plain.png", SurveyOptions{}, "no georeferencing");
  writeFileAtomic(dir / "dsm.asc", asciiGrid("-9999", "13", "10"));
  gdal(dir, "gdal_translate -q -of GTiff -a_srs EPSG:32633 dsm.asc dsm.tif");
  SurveyOptions far;
  far.window = std::array<double, 3>{5000.0, 5000.0, 10.0};
  refused(dir / "dsm.tif", far, "outside the raster");
  writeFileAtomic(dir / "void.asc", asciiGrid("-9999", "-9999", "-9999"));
  gdal(dir, "gdal_translate -q -of GTiff void.asc void.tif");
  refused(dir / "void.tif", SurveyOptions{}, "nodata");
  gdal(dir, "gdal_translate -q -of GTiff -a_srs EPSG:4326 dsm.asc degrees.tif");
  refused(dir / "degrees.tif", SurveyOptions{}, "geographic");
  writeFileAtomic(dir / "noise.tif", std::string("II*\0 not really a tiff", 22));
  refused(dir / "noise.tif", SurveyOptions{}, "not a raster");
  SurveyOptions zero;
  zero.cell_m = 0.0;
  refused(dir / "dsm.tif", zero, "--cell");
}

}  // namespace
}  // namespace autoland::scenes
