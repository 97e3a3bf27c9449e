// bench/relax.py's baseline: Geometrize's own library (github.com/Tw1ddle/geometrize-lib), built from a checkout
// the bench is pointed to, run as its ImageRunner runs: shapes added one step at a time until COUNT are in.
//
//   geometrize_driver IN.rgba WIDTH HEIGHT TYPES COUNT CANDIDATES MUTATIONS ALPHA SEED OUT.rgba
//
// IN and OUT are raw 8-bit RGBA; TYPES is Geometrize's bit mask (shapetypes.h).  Prints the seconds the steps
// took (not reading or writing) and the number of shapes.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

#include "geometrize/bitmap/bitmap.h"
#include "geometrize/runner/imagerunner.h"
#include "geometrize/runner/imagerunneroptions.h"
#include "geometrize/shape/shapetypes.h"

int main(int argc, char **argv)
{
    if (argc != 11) {
        std::fprintf(stderr, "usage: %s IN.rgba W H TYPES COUNT CANDIDATES MUTATIONS ALPHA SEED OUT.rgba\n", argv[0]);
        return 2;
    }
    const unsigned w = std::atoi(argv[2]), h = std::atoi(argv[3]), count = std::atoi(argv[5]);
    std::ifstream in(argv[1], std::ios::binary);
    std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (data.size() != std::size_t(w) * h * 4) {
        std::fprintf(stderr, "%s: expected %u bytes\n", argv[1], w * h * 4);
        return 1;
    }
    geometrize::Bitmap target(w, h, data);
    geometrize::ImageRunner runner(target);
    geometrize::ImageRunnerOptions options;
    options.shapeTypes = static_cast<geometrize::ShapeTypes>(std::atoi(argv[4]));
    options.shapeCount = std::atoi(argv[6]);
    options.maxShapeMutations = std::atoi(argv[7]);
    options.alpha = static_cast<std::uint8_t>(std::atoi(argv[8]));
    options.seed = std::atoi(argv[9]);
    unsigned added = 0, steps = 0;
    const auto start = std::chrono::steady_clock::now();
    while (added < count && steps < 100 * count) {
        added += runner.step(options).size();
        steps++;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto &pixels = runner.getCurrent().getDataRef();
    std::ofstream(argv[10], std::ios::binary).write(reinterpret_cast<const char *>(pixels.data()), pixels.size());
    std::printf("%.4f %u\n", seconds, added);
    return 0;
}
