#include <autoland/baselines/baselines.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/jobs/train.hpp>

namespace autoland::jobs {

namespace fs = std::filesystem;

TrainReport trainHinzmann(const fs::path& dataset, const fs::path& model, int max_frames) {
  const io::DatasetReader reader(dataset);
  cv::Mat train_x, held_x;
  std::vector<int> train_y, held_y;
  TrainReport report;
  for (const std::string& scene : reader.info().scenes) {
    auto frames = reader.frames(scene);
    if (max_frames > 0 && static_cast<int>(frames.size()) > max_frames) frames.resize(max_frames);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const cv::Mat rgb = reader.loadRgb(scene, frames[i]), sem = reader.loadSemantic(scene, frames[i]);
      if (rgb.empty() || sem.empty()) continue;
      ++report.frames;
      const bool held = report.frames % 5 == 0;
      baselines::collectTrainingPatches(rgb, sem, 32, held ? held_x : train_x, held ? held_y : train_y);
    }
  }
  if (report.frames == 0) throw IoError(dataset.string() + ": no frame has both rgb and semantic images to train on");
  if (train_y.size() < 10) throw std::invalid_argument("too few labelled patches to train on (" + std::to_string(train_y.size()) + ")");
  baselines::TextureClassifier forest;
  forest.train(train_x, train_y);
  std::size_t right = 0;
  for (int r = 0; r < held_x.rows; ++r) {
    const std::vector<float> f(held_x.ptr<float>(r), held_x.ptr<float>(r) + baselines::kTextureFeatureCount);
    right += (forest.probability(f) >= 0.5f) == (held_y[static_cast<std::size_t>(r)] == 1);
  }
  report.patches = train_y.size() + held_y.size();
  for (int y : train_y) report.positives += y;
  for (int y : held_y) report.positives += y;
  report.held_out = held_y.size();
  report.held_out_accuracy = held_y.empty() ? 0.0 : static_cast<double>(right) / held_y.size();
  forest.save(model.string());
  return report;
}

}  // namespace autoland::jobs
