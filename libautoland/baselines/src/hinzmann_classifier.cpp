// Hinzmann et al. 2018 (Free LSD): the texture classifier, a random forest of OpenCV's, with its model file
// (`autoland train hinzmann` writes it, `--model` reads it). On its own, as a reader of files from outside
// (autoland_reader_sources: under the sanitizers it keeps every UBSan check, and the fuzz targets see its branches).
#include <autoland/base/files.hpp>
#include <autoland/baselines/baselines.hpp>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace autoland::baselines {

// ---------------------------------------------------------------- classifier
struct TextureClassifier::Impl {
  cv::Ptr<cv::ml::RTrees> forest;
};

TextureClassifier::TextureClassifier() : impl_(std::make_shared<Impl>()) {}
TextureClassifier::~TextureClassifier() = default;

bool TextureClassifier::trained() const { return impl_->forest && impl_->forest->isTrained(); }

void TextureClassifier::train(const cv::Mat& samples, const std::vector<int>& labels, int trees, int max_depth) {
  if (samples.rows != static_cast<int>(labels.size()) || samples.cols != kTextureFeatureCount || samples.rows < 2) {
    throw std::invalid_argument("TextureClassifier::train: need at least 2 samples of 22 features, one label each");
  }
  cv::Mat responses(static_cast<int>(labels.size()), 1, CV_32S);
  for (std::size_t i = 0; i < labels.size(); ++i) responses.at<int>(static_cast<int>(i)) = labels[i];
  auto forest = cv::ml::RTrees::create();
  forest->setMaxDepth(max_depth);
  forest->setMinSampleCount(2);
  forest->setActiveVarCount(0);  // sqrt(22) features per split
  forest->setCalculateVarImportance(false);
  forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, trees, 0));
  // OpenCV's forest draws from the thread's global RNG: a fixed seed gives the same forest from the same
  // data, and the caller's RNG state is put back afterwards so that other code's numbers do not change.
  const cv::RNG caller_rng = cv::theRNG();
  cv::theRNG().state = 20180501;
  try {
    forest->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses));
  } catch (...) {
    cv::theRNG() = caller_rng;
    throw;
  }
  cv::theRNG() = caller_rng;
  impl_->forest = forest;
}

float TextureClassifier::probability(const std::vector<float>& features) const {
  if (!trained()) return 1.0f;
  cv::Mat votes;
  impl_->forest->getVotes(cv::Mat(1, kTextureFeatureCount, CV_32F, const_cast<float*>(features.data())), votes, 0);
  // Row 0: class labels; row 1: the votes for each.
  int yes = 0, total = 0;
  for (int c = 0; c < votes.cols; ++c) {
    total += votes.at<int>(1, c);
    if (votes.at<int>(0, c) == 1) yes += votes.at<int>(1, c);
  }
  return total > 0 ? static_cast<float>(yes) / total : 0.0f;
}

void TextureClassifier::save(const std::string& path) const {
  if (!trained()) throw std::runtime_error("TextureClassifier::save: the classifier is not trained");
  // Encoded in memory, then written through a temporary name and a rename like every other file.
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "autoland_model" << "hinzmann-texture-forest";
  fs << "version" << kModelVersion;
  fs << "feature_count" << kTextureFeatureCount;
  fs << "forest" << "{";
  impl_->forest->write(fs);
  fs << "}";
  writeFileAtomic(path, fs.releaseAndGetString());
}

TextureClassifier TextureClassifier::load(const std::string& path) {
  cv::FileStorage fs;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    throw std::runtime_error("cannot read model " + path + ": no such file");
  }
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const std::exception&) {
    // cv::Exception on a syntax error; std::length_error and others from the parser on some corrupt files
  }
  if (!fs.isOpened()) throw std::runtime_error("cannot read model " + path);
  TextureClassifier c;
  auto forest = cv::ml::RTrees::create();
  try {
    if (static_cast<std::string>(fs["autoland_model"]) != "hinzmann-texture-forest") {
      throw std::runtime_error(path + ": not a hinzmann texture model");
    }
    if (static_cast<int>(fs["version"]) != kModelVersion) {
      throw std::runtime_error(path + ": model version " + std::to_string(static_cast<int>(fs["version"])) +
                               ", this build reads version " + std::to_string(kModelVersion));
    }
    if (static_cast<int>(fs["feature_count"]) != kTextureFeatureCount) throw std::runtime_error(path + ": wrong feature count");
    forest->read(fs["forest"]);
  } catch (const cv::Exception& e) {
    // e.err is OpenCV's one-line reason; what() spans lines (the file, the line and the function).
    throw std::runtime_error(path + ": corrupt model (" + e.err + " in " + e.func + ")");
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": corrupt model (" + std::string(e.what()) + ")");
  }
  if (!forest->isTrained()) throw std::runtime_error(path + ": the model holds no trained forest");
  c.impl_->forest = forest;
  return c;
}

}  // namespace autoland::baselines
