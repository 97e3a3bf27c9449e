"""A photo painted by one of the methods: what img2strokes does once its options are parsed.

The one place that knows every method (it sits above the method folders,
which never import each other): the photo and the method's other images
are loaded, the method paints, and the painting records its source.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from strokefmt.format.errors import StrokeError
from strokefmt.format.limits import MAX_PHOTO_PIXELS

#: The methods, by their papers' first authors, and the names they had before.
METHODS = ("haeberli", "kasao", "guo", "hertzmann", "tong")
ALIASES = {"sample": "haeberli", "algorithmic": "kasao", "example": "guo"}
#: What the painting's meta says when no photo was given.
BUILTIN_SOURCE = "skimage.data.astronaut"


def method_name(name: str) -> str:
    """The method's name (``haeberli``, ``kasao``, ``guo``, ``hertzmann``, ``tong``) from it or its former name.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990; Kasao and Miyata,
    "Algorithmic Painter", The Visual Computer 22(1), 2006; Guo et al., "Example based painting generation",
    J. Zhejiang Univ. SCIENCE A 7(7), 2006; Hertzmann, "Painterly Rendering with Curved Brush Strokes of
    Multiple Sizes", SIGGRAPH 1998; Tong et al., "Im2Oil", ACM Multimedia 2022.
    """
    canonical = ALIASES.get(name, name)
    if canonical not in METHODS:
        raise StrokeError("usage", f"method {name!r}: use one of {', '.join(METHODS)}")
    return canonical


@dataclass
class Images:
    """The files a painting is made from besides the photo (each optional).

    Attributes
    ----------
    focus, direction : str
        Haeberli: where detail goes (bright: more), and the image whose hue or normals give directions.
    depth : str
        Haeberli's depth cue, for every method: white near (warmer), black far (cooler).
    example, library, curves, labels, ground_out : str
        Guo: the example painting, a brush library folder, key curves, a label image of the photo's regions,
        and where to write the grounding layer.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990; Kasao and Miyata,
    "Algorithmic Painter", The Visual Computer 22(1), 2006; Guo et al., "Example based painting generation",
    J. Zhejiang Univ. SCIENCE A 7(7), 2006.
    """

    focus: str | None = None
    direction: str | None = None
    depth: str | None = None
    example: str | None = None
    library: str | None = None
    curves: str | None = None
    labels: str | None = None
    ground_out: str | None = None


@dataclass
class PhotoJob:
    """A method and its options: ``haeberli`` a SampleOptions, ``kasao`` an AlgorithmicOptions (and the brush
    its strokes get, None for its own; ``painter`` one of methods.painters.PAINTERS instead), ``guo`` an
    ExampleOptions, ``hertzmann`` a (Style, seed) pair, ``tong`` a TongOptions.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990; Kasao and Miyata,
    "Algorithmic Painter", The Visual Computer 22(1), 2006; Guo et al., "Example based painting generation",
    J. Zhejiang Univ. SCIENCE A 7(7), 2006.
    """

    method: str = "haeberli"
    haeberli: object = None
    kasao: object = None
    kasao_shape: str | None = None
    painter: str | None = None
    guo: object = None
    hertzmann: object = None
    tong: object = None
    images: Images = field(default_factory=Images)
    depth_amount: float = 1.0
    max_pixels: int = MAX_PHOTO_PIXELS


def paint_photo(job: PhotoJob, photo: str | None):
    """The painting of the image file ``photo`` (None: scikit-image's astronaut) by ``job.method``.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990; Kasao and Miyata,
    "Algorithmic Painter", The Visual Computer 22(1), 2006; Guo et al., "Example based painting generation",
    J. Zhejiang Univ. SCIENCE A 7(7), 2006.
    """
    from strokefmt.imaging.imageio import load_photo

    pixels = load_photo(photo, job.max_pixels)
    if job.images.depth:
        from strokefmt.imaging.spice import depth_cue, depth_for
        depth = depth_for(load_photo(job.images.depth, job.max_pixels, colour=False), pixels.shape)
        pixels = pixels.copy()
        pixels[..., :3] = depth_cue(pixels[..., :3], depth, job.depth_amount)
    method = method_name(job.method)
    if method == "guo":
        painting = _paint_guo(job, pixels)
    elif method == "hertzmann":
        from strokefmt.methods.hertzmann.painter import paint
        from strokefmt.methods.hertzmann.styles import STYLES
        style, seed = job.hertzmann or (STYLES["impressionist"], 0)
        painting = paint(pixels[..., :3], style, seed=seed)
    elif method == "kasao":
        painting = _paint_kasao(job, pixels)
    elif method == "tong":
        from strokefmt.methods.tong.painter import TongOptions, paint
        painting = paint(pixels[..., :3], job.tong or TongOptions())
    else:
        painting = _paint_haeberli(job, pixels)
    painting.header.meta["source"] = photo or BUILTIN_SOURCE
    return painting


def _paint_haeberli(job, pixels):
    from strokefmt.imaging.imageio import load_photo
    from strokefmt.methods.haeberli.sample import SampleOptions, paint

    focus = load_photo(job.images.focus, job.max_pixels, colour=False)[..., :3].mean(axis=2) if job.images.focus else None
    direction = load_photo(job.images.direction, job.max_pixels, colour=False) if job.images.direction else None
    return paint(pixels, job.haeberli or SampleOptions(), focus=focus, direction_image=direction)


def _paint_kasao(job, pixels):
    from strokefmt.methods.kasao.painter import AlgorithmicOptions, paint

    if job.painter is not None:
        from strokefmt.methods.painters import paint_painter
        return paint_painter(pixels[..., :3], job.painter, seed=job.haeberli.seed if job.haeberli else 0)

    painting = paint(pixels[..., :3], job.kasao or AlgorithmicOptions())
    if job.kasao_shape is not None:
        painting.strokes["shape"] = painting.header.brush_index(job.kasao_shape, add=True)
    return painting


def _paint_guo(job, pixels):
    from strokefmt.imaging.imageio import load_labels, load_photo, write_opaque
    from strokefmt.methods.guo import brushes
    from strokefmt.methods.guo.library_files import read_library
    from strokefmt.methods.guo.painter import ExampleOptions, paint

    im = job.images
    example = load_photo(im.example, job.max_pixels)[..., :3] if im.example else None
    if im.library:
        library = read_library(im.library)
    elif im.example:
        from strokefmt.methods.guo.library_cache import library_for_example
        library, prefix = library_for_example(im.example, example, (job.guo or ExampleOptions()).seed)
        library.path_prefix = prefix
    else:
        library = brushes.builtin_library()
    h, w = pixels.shape[:2]
    curves = None
    if im.curves:
        from strokefmt.methods.guo.curves import check_inside, read_curves
        curves = read_curves(im.curves)
        check_inside(curves, w, h, im.curves, slack=1.0, what="photo")
    labels = load_labels(im.labels, job.max_pixels, (h, w)) if im.labels else None
    painting, ground, _ = paint(pixels[..., :3], library, example=example, curves=curves, labels=labels,
                                options=job.guo or ExampleOptions())
    if im.ground_out:
        write_opaque(im.ground_out, ground)
    return painting
