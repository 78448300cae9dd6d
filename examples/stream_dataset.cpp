// The streaming API over a dataset (find_package(autoland COMPONENTS core io)): every frame of a scene, in the
// dataset's order, through one LandingSiteStream, as the UAV's node runs it in flight: the paper's detector, the global
// site list and its clusters. Prints a line per frame and the best clusters at the end.
// Usage: stream_dataset DATASET [SCENE]
#include <autoland/core/stream.hpp>
#include <autoland/io/dataset.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: stream_dataset DATASET [SCENE]\n");
    return 2;
  }
  try {
    const autoland::io::DatasetReader reader(argv[1]);  // IoError with one line on a missing or corrupt dataset
    const std::string scene = argc > 2 ? argv[2] : reader.info().scenes.front();
    autoland::LandingSiteStream stream;
    double stamp_s = 0.0;
    for (const autoland::io::FrameRecord& record : reader.frames(scene)) {
      const autoland::DetectorFrame f = reader.loadFrame(scene, record);
      stream.process(f.depth_m, f.camera, f.T_W_C, stamp_s += 0.1);
      std::printf("%s: %zu candidates, %zu sites, %zu clusters\n", record.frame_id.c_str(), stream.candidates().size(),
                  stream.sites().size(), stream.clusters().size());
    }
    const autoland::ClusterSpan clusters = stream.clusters();
    std::printf("frames=%zu sites=%zu clusters=%zu\n", stream.frames(), stream.sites().size(), clusters.size());
    for (std::size_t i = 0; i < std::min<std::size_t>(3, clusters.size()); ++i) {
      const autoland::Cluster& c = clusters[i];
      std::printf("cluster %zu: p_W (%.2f, %.2f, %.2f) m, %zu sites\n", i + 1, c.p_W.x(), c.p_W.y(), c.p_W.z(), c.members.size());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stream_dataset: %s\n", e.what());
    return 1;
  }
}
