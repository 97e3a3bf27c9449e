"""The painter's algorithm: layers, partitions, stamps, background."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.format.limits import MAX_WHOLE_RENDER_PIXELS
from strokefmt.render.backends import Backend, resolve
from strokefmt.render.colour import background_colour, stroke_colours
from strokefmt.render.geometry import FILL, PARTITION_KINDS, PATH, TEXTURE, brush_kinds, to_pixels
from strokefmt.render.options import RenderOptions
from strokefmt.render.sizing import check_pixels, output_size  # noqa: F401  (output_size: strokefmt.render's)


def render(painting, width: int, height: int, options: RenderOptions | None = None, *,
           max_pixels: int = MAX_WHOLE_RENDER_PIXELS, **fields) -> np.ndarray:
    """Render ``painting`` to a premultiplied RGBA float32 image (height, width, 4).

    Parameters
    ----------
    painting : Painting
    width, height : int
        Output size in pixels; the canvas is mapped onto it.
    options : RenderOptions, optional
        How to draw; ``fields`` (backend=, blend=, ...) make one instead, or change the one given.
    max_pixels : int
        Refuse larger images.

    Returns
    -------
    numpy.ndarray
        Colour premultiplied by alpha, in the blending space.
    """
    options = (options or RenderOptions()).with_(**fields) if fields else (options or RenderOptions())
    check_pixels(width, height, max_pixels)
    out = []
    render_bands(painting, width, height, lambda y, rows: out.append(rows), options, band_rows=height)
    return out[0]


def render_pixels(header, ps, strokes, width, height, options: RenderOptions, backend: Backend, *,
                  row0: int = 0, col0: int = 0, textures=None, ground=None, medium=None, canvas=None):
    """Render strokes already in pixel space over the pixel window starting at
    (``col0``, ``row0``) (band and tile rendering); ``medium`` is the paint's state for the window
    (strokefmt.render.medium), or None for flat colour; ``canvas``, memory of the window's shape to draw
    in (a last band's), or None."""
    if row0 or col0:
        ps = ps.select(slice(None))
        ps.cy = ps.cy - row0
        ps.cx = ps.cx - col0
        if ps.parts is not None:
            ps.parts = ps.parts.copy()
            ps.parts[:, 1::2] -= row0
            ps.parts[:, 0::2] -= col0
        if ps.paths is not None:
            ps.paths = ps.paths.shifted(col0, row0)
    canvas = washed_canvas(header, width, height, options, ground, row0, col0, out=canvas)
    for partition, stamps in layer_runs(ps, strokes, height, width):
        draw_run(canvas, ps, partition, stamps, backend, textures, medium)
    return canvas


def washed_canvas(header, width: int, height: int, options: RenderOptions, ground=None, row0: int = 0,
                  col0: int = 0, out=None) -> np.ndarray:
    """The window's canvas before the first stroke: the background wash, and the ``ground`` sampler's image
    over it; in ``out`` when it is a (height, width, 4) float32 array."""
    colour = background_colour(header, options.background, blend=options.blend)
    if options.medium is not None and options.medium.space != "rgb":  # the paper, in the medium's values
        from strokefmt.render.pigment import paper_in
        colour = paper_in(options.medium.space, colour, options.background is not None, options.blend)
    canvas = _washed(height, width, colour, out)
    if getattr(ground, "over", None) is not None and canvas.flags.c_contiguous:  # in one compiled pass
        ground.over(canvas, row0, col0)
    elif ground is not None:  # the ground image over the wash: its window of rows and columns
        for y in range(0, height, 256):  # a block of rows at a time: no image-sized temporaries
            block = canvas[y:y + 256]
            g = ground(row0 + y, col0, len(block), width)
            block *= 1 - g[..., 3:4]
            block += g
    return canvas


def layer_runs(ps, strokes, height: int, width: int):
    """The painter's order: for each value of the layer column, in rising order, the indices of its partition
    strokes (drawn first, as one partition) and of its stamps (drawn after, in file order), of the strokes
    that reach the ``width`` x ``height`` window."""
    layers = strokes["layer"] if "layer" in strokes.dtype.names else np.zeros(len(strokes), np.int64)
    is_partition = np.isin(ps.kind, PARTITION_KINDS)
    on_band = _touches_rows(ps, height, width) | is_partition
    for layer in distinct(layers):
        in_layer = (layers == layer) & on_band
        yield np.flatnonzero(in_layer & is_partition), np.flatnonzero(in_layer & ~is_partition)


def draw_run(canvas, ps, partition, stamps, backend: Backend, textures, medium=None) -> None:
    """Draw the strokes ``ps[partition]`` as one partition, then the stamps ``ps[stamps]`` in order."""
    if len(partition):
        from strokefmt.render.partition import draw_partition
        draw_partition(canvas, ps.select(partition))
    if len(stamps):
        _draw_stamps(canvas, ps.select(stamps), backend, textures, medium)


def _washed(height: int, width: int, colour: np.ndarray, out=None) -> np.ndarray:
    """A (height, width, 4) float32 canvas of one colour (in the first rows of ``out`` when it has the width and rows
    enough), filled a row at a time (numpy's broadcast of a four-value colour takes ten times as long: its inner
    loop is four items long)."""
    shape = (height, width, 4)
    fits = out is not None and out.dtype == np.float32 and out.shape[1:] == shape[1:] and len(out) >= height
    canvas = out[:height] if fits else np.empty(shape, np.float32)
    canvas.reshape(height, width * 4)[:] = np.tile(colour.astype(np.float32), width)
    return canvas


def distinct(values: np.ndarray) -> np.ndarray:
    """The sorted distinct values (np.unique without its import of numpy.ma, a tenth of a small render's time)."""
    ordered = np.sort(values)
    return ordered[np.concatenate([[True], ordered[1:] != ordered[:-1]])] if len(ordered) else ordered


def resolve_backend(backend: str) -> str:
    """The name of the backend that draws for ``backend`` ('auto': the first that imports)."""
    return resolve(backend).name


def _draw_stamps(canvas, ps, backend: Backend, textures, medium=None):
    """Draw stamps in order: runs of plain shapes by the backend, per-pixel ones by numpy (or, under the
    compiled backend, textures and paths by their kernels); ``medium`` the window's paint layer or None."""
    from strokefmt.render.stamp_numpy import draw_stamps

    draw = backend.draw()
    if draw is None and not np.isin(ps.kind, (PATH, FILL)).any():
        draw_stamps(canvas, ps, textures, medium)
        return
    # runs of path strokes by the compiled path kernel (or numpy), of plain shapes by the backend, of
    # unshaded textures by the compiled texture kernel (with the compiled backend), of shaded stamps by numpy
    is_path = (ps.kind == PATH) | (ps.kind == FILL)
    group = np.where(is_path, 3, np.where(ps.shade != 0, 2, np.where(ps.kind == TEXTURE, 1, 0)))
    edges = np.flatnonzero(np.diff(group)) + 1
    painted = {} if medium is None else {"medium": medium}
    for run in np.split(np.arange(len(ps)), edges):
        if not len(run):
            continue
        part = ps.select(run)
        if group[run[0]] == 3:
            from strokefmt.render.path_strokes import draw_paths
            draw_paths(canvas, part, backend.compiled, textures, medium)
        elif group[run[0]] == 0 and draw is not None:
            draw(canvas, part, **painted)
        elif group[run[0]] == 1 and backend.compiled:
            from strokefmt.render.stamp_texture import draw as draw_textures
            draw_textures(canvas, part, textures, medium)
        else:
            draw_stamps(canvas, part, textures, medium)


def _touches_rows(ps, height, width=None):
    """Stamps whose footprint reaches the window (the others cannot paint in it)."""
    from strokefmt.render.geometry import extent
    r = extent(ps)
    inside = (ps.cy + r > 0) & (ps.cy - r < height)
    if width is not None:
        inside &= (ps.cx + r > 0) & (ps.cx - r < width)
    return inside


def render_bands(painting, width: int, height: int, write_rows, options: RenderOptions | None = None, *,
                 band_rows: int = 256, progress=None, window=None, reuse: bool = False):
    """Render in bands of ``band_rows`` rows, calling ``write_rows(y, rows)`` for each.

    Parameters
    ----------
    painting : Painting
    width, height : int
        Size of the whole image the canvas maps onto.
    write_rows : callable
        Gets the first row (relative to the window) and the band's pixels.
    options : RenderOptions
    window : (x0, y0, w, h), optional
        Only this pixel rectangle of the whole image (a tile).
    reuse : bool
        Draw each band in the memory of the one before (``write_rows`` must not keep the rows it is given):
        a fresh band's pages cost more to fault in than a flat band's strokes to draw (washing a new 64 MB
        band took 0.18-0.23 s here, one already touched 3 ms).

    Memory holds the strokes and one band; each band (and tile) is drawn with
    margins inside the whole image, so its pixels equal a single pass's.
    """
    options = options or RenderOptions()
    scene = prepare_scene(painting, width, height, options)
    header, ps, strokes = scene.header, scene.ps, scene.strokes
    wx, wy, ww, wh = window if window is not None else (0, 0, width, height)
    left, right = min(scene.reach, wx), min(scene.reach, width - wx - ww)
    bands = range(0, wh, band_rows)
    # each band's rows, and the rows drawn above and below it: as many as the scene reaches, inside the image
    shapes = {y: (rows, min(scene.reach, wy + y), min(scene.reach, height - (wy + y + rows)))
              for y, rows in ((y, min(band_rows, wh - y)) for y in bands)}
    # (one canvas for the tallest band, each band drawn in its first rows: bands with margins differ in height)
    spare = np.empty((max(sum(shape) for shape in shapes.values()), ww + left + right, 4), np.float32) \
        if reuse and len(bands) > 1 else None
    for y in (progress(bands) if progress else bands):
        rows, top, bottom = shapes[y]
        origin = (wx - left, wy + y - top)
        layer = paint_layer(options.medium, header, rows + top + bottom, ww + left + right, origin, width,
                            options.blend)
        band = render_pixels(header, ps, strokes, ww + left + right, rows + top + bottom, options, scene.backend,
                             row0=origin[1], col0=origin[0], textures=scene.textures, ground=scene.ground,
                             medium=layer, canvas=spare)
        if layer is not None:
            from strokefmt.render.impasto import finish
            finish(band, layer)
        write_rows(y, band[top:top + rows, left:left + ww])


@dataclass
class Scene:
    """A painting made ready to draw at one output size: its strokes in pixels (``ps``, with ``strokes`` the
    records they come from, a path one stroke), the backend, the texture brushes, the ground sampler (a ground
    image or a medium's toned ground, or None), and the margin a window is drawn with."""

    header: object
    ps: object
    strokes: np.ndarray
    backend: Backend
    textures: object
    ground: object
    reach: int


def prepare_scene(painting, width: int, height: int, options: RenderOptions) -> Scene:
    """What every window of a ``width`` x ``height`` render of ``painting`` shares (:class:`Scene`)."""
    header, strokes = painting.header, painting.strokes
    backend = resolve(options.backend, medium=options.medium is not None)
    kinds = brush_kinds(header, options.brush)
    colours = stroke_colours(header, strokes, blend=options.blend)
    space = "rgb" if options.medium is None else options.medium.space
    if space != "rgb":  # pigment that mixes as paint does paints in its own values (render/pigment.py)
        from strokefmt.render.pigment import into
        colours[:, :3] = into(space, colours[:, :3], options.blend)
    ps = to_pixels(strokes, width / header.width, height / header.height, colours, kinds)
    if options.medium is not None:
        from strokefmt.render.medium import stroke_seeds
        ps.seed = stroke_seeds(strokes)
    from strokefmt.render.path_strokes import path_strokes
    ps, strokes, _ = path_strokes(ps, strokes, in_medium=options.medium is not None)
    textures = None
    if any(k[0] == TEXTURE for k in kinds):
        from strokefmt.render.textures import Textures
        textures = Textures(kinds, folders=options.brush_folders, blend=options.blend)
    ground_at = None if options.ground is None else _ground_sampler(options.ground, width, height, options.blend)
    if ground_at is None and options.medium is not None and options.medium.ground > 0:
        from strokefmt.render.underpainting import ground_sampler, underpainting
        under = underpainting(painting, options)  # a toned ground where the strokes cover the canvas
        ground_at = None if under is None else ground_sampler(under, width, height)
    if ground_at is not None and space != "rgb":
        from strokefmt.render.pigment import ground_in
        ground_at = ground_in(space, ground_at, options.blend)
    return Scene(header, ps, strokes, backend, textures, ground_at, _margin(ps, backend, options.medium is not None))


def _margin(ps, backend: Backend, medium: bool) -> int:
    """Rows and columns drawn beyond each band's and tile's edges: the backend's (skia's anti-aliasing
    depends on where a shape is clipped), and one for the slopes of a medium's relief."""
    from strokefmt.render.geometry import extent
    stamps = ~np.isin(ps.kind, PARTITION_KINDS)
    reach = int(min(backend.margin, np.ceil(extent(ps)[stamps].max()) + 1)) if stamps.any() else 0
    return max(reach, 1 if medium else 0)


def paint_layer(medium, header, rows: int, cols: int, origin, full_width: int, blend: str = "linear"):
    """A band's paint layer, or None without a medium."""
    if medium is None:
        return None
    from strokefmt.render.impasto import PaintLayer
    scale = full_width / header.width
    return PaintLayer.over(medium, rows, cols, origin, scale, max(header.width, header.height), blend)


def _ground_sampler(image: np.ndarray, width: int, height: int, blend: str):
    """A function giving the ground image, stretched over the whole output, for a window
    (premultiplied, in the blending space)."""
    from strokefmt.format.colorspace import srgb_to_linear
    from strokefmt.imaging.sampling import sample_grid
    img = np.asarray(image, np.float32)
    if img.shape[2] == 3:
        img = np.dstack([img, np.ones(img.shape[:2], np.float32)])
    gh, gw = img.shape[:2]

    def window(row0, col0, rows, cols):
        ys = (np.arange(row0, row0 + rows) + 0.5) * gh / height - 0.5
        xs = (np.arange(col0, col0 + cols) + 0.5) * gw / width - 0.5
        # scipy's map_coordinates of each channel (order 1) inside the image, all four channels at once
        out = sample_grid(img, np.clip(ys, 0, gh - 1), np.clip(xs, 0, gw - 1))
        rgb = srgb_to_linear(np.clip(out[..., :3], 0, 1)) if blend == "linear" else out[..., :3]
        alpha = np.clip(out[..., 3:4], 0, 1)
        return np.concatenate([rgb * alpha, alpha], axis=-1).astype(np.float32)
    return window
