// bench/geometrize_io.py's driver: Geometrize's ImageRunner, then its own raster, JSON and SVG of the shapes.
//   geometrize_export IN.rgba W H TYPES COUNT SEED OUT.rgba OUT.json OUT.svg
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

#include "geometrize/bitmap/bitmap.h"
#include "geometrize/exporter/shapejsonexporter.h"
#include "geometrize/exporter/svgexporter.h"
#include "geometrize/runner/imagerunner.h"
#include "geometrize/runner/imagerunneroptions.h"
#include "geometrize/shaperesult.h"
#include "geometrize/shape/shapetypes.h"
#include "geometrize/shape/rectangle.h"
#include "geometrize/commonutil.h"

int main(int argc, char **argv)
{
    if (argc != 10) {
        std::fprintf(stderr, "usage: %s IN.rgba W H TYPES COUNT SEED OUT.rgba OUT.json OUT.svg\n", argv[0]);
        return 2;
    }
    const unsigned w = std::atoi(argv[2]), h = std::atoi(argv[3]), count = std::atoi(argv[5]);
    std::ifstream in(argv[1], std::ios::binary);
    std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (data.size() != std::size_t(w) * h * 4)
        return 1;
    geometrize::Bitmap target(w, h, data);
    geometrize::ImageRunner runner(target);
    geometrize::ImageRunnerOptions options;
    options.shapeTypes = static_cast<geometrize::ShapeTypes>(std::atoi(argv[4]));
    options.shapeCount = 50;
    options.maxShapeMutations = 100;
    options.alpha = 128;
    options.seed = std::atoi(argv[6]);
    // as Geometrize's own apps export: the background rectangle of the image's average colour first
    std::vector<geometrize::ShapeResult> shapes;
    const geometrize::rgba average = geometrize::commonutil::getAverageImageColor(target);
    auto background = std::make_shared<geometrize::Rectangle>(0.0f, 0.0f, static_cast<float>(w), static_cast<float>(h));
    shapes.push_back(geometrize::ShapeResult{0, average, background});
    unsigned steps = 0;
    while (shapes.size() < count + 1 && steps < 100 * count) {
        for (auto &r : runner.step(options))
            shapes.push_back(r);
        steps++;
    }
    const auto &pixels = runner.getCurrent().getDataRef();
    std::ofstream(argv[7], std::ios::binary).write(reinterpret_cast<const char *>(pixels.data()), pixels.size());
    std::ofstream(argv[8]) << geometrize::exporter::exportShapeJson(shapes);
    std::ofstream(argv[9]) << geometrize::exporter::exportSVG(shapes, w, h);
    std::printf("%zu\n", shapes.size());
    return 0;
}
