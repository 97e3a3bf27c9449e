"""The photo analysis's compiled kernels against the libraries they replace: CIE L*a*b* against scikit-image's
rgb2lab, SLIC against scikit-image's slic (the same labels), the pre-blur against scipy's gaussian_filter and
the segment moments against numpy.bincount (the same doubles)."""

import numpy as np
import pytest


def _photos():
    from skimage import data, transform
    astronaut = data.astronaut() / 255.0
    # past one band of the kernels (16 rows), odd sizes, a grey image and a dark one (SLIC stretches it)
    return {
        "astronaut": transform.resize(astronaut, (203, 157), anti_aliasing=True),
        "coffee-dark": data.coffee()[::3, ::3] / 255.0 * 0.35 + 0.05,
        "camera-grey": np.repeat(data.camera()[::4, ::4, None] / 255.0, 3, axis=2),
        "noise": np.random.default_rng(3).uniform(0, 1, (37, 61, 3)),
    }


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_lab_matches_scikit_image(dtype):
    from skimage.color import rgb2lab

    from strokefmt.imaging.lab import image_lab
    rgb = np.random.default_rng(0).uniform(-0.05, 1.05, (70, 90, 3)).astype(dtype)
    ours, theirs = image_lab(rgb), rgb2lab(rgb)
    assert ours.dtype == dtype and ours.shape == rgb.shape
    # float32: scikit-image computes in float32, we in double rounded once
    assert np.abs(ours - theirs).max() < (1e-9 if dtype == np.float64 else 3e-4)


def test_lab_of_8_bit_levels_in_each_form_a_reader_gives():
    # the kernel answers the 256 levels from a table: k / 255, its float, and k times the float 1 / 255
    from skimage.color import rgb2lab

    from strokefmt.imaging.lab import image_lab
    k = np.arange(256)
    grid = np.stack(np.meshgrid(k, k[::5], k[::7], indexing="ij"), axis=-1).reshape(-1, 1, 3)
    for rgb in (grid / 255.0, (grid / 255.0).astype(np.float32).astype(np.float64),
                (grid.astype(np.float32) * np.float32(1 / 255)).astype(np.float64)):
        assert np.abs(image_lab(rgb) - rgb2lab(rgb)).max() < 1e-9


def test_lab_refuses_other_than_three_channels():
    from strokefmt.imaging.lab import image_lab
    with pytest.raises(ValueError, match="3 channels"):
        image_lab(np.zeros((4, 4, 4)))


@pytest.mark.parametrize("name", ["astronaut", "coffee-dark", "camera-grey", "noise"])
@pytest.mark.parametrize("compactness, sigma", [(5.0, 0.5), (10.0, 0.0), (20.0, 1.3)])
def test_slic_labels_are_scikit_images(name, compactness, sigma):
    from skimage.color import rgb2lab
    from skimage.segmentation import slic

    from strokefmt.imaging.slic import slic_lab
    img = _photos()[name]
    n = max(1, img.shape[0] * img.shape[1] // 60)
    theirs = slic(img, n_segments=n, compactness=compactness, sigma=sigma, convert2lab=True, start_label=0,
                  enforce_connectivity=True, channel_axis=-1)
    stretched = (img - img.min()) / (img.max() - img.min())
    ours = slic_lab(rgb2lab(stretched), n, compactness=compactness, sigma=sigma)
    assert ours.dtype == np.int64 and np.array_equal(ours, theirs)


@pytest.mark.parametrize("shape, sigma", [((1, 9), 0.5), ((3, 2), 2.0), ((41, 23), 0.5), ((57, 40), 3.3)])
def test_slic_blur_is_scipys_to_the_bit(shape, sigma):
    from scipy.ndimage import gaussian_filter

    from strokefmt.imaging.slic import _smoothed_planes
    lab = np.random.default_rng(1).normal(0, 30, shape + (3,))
    theirs = gaussian_filter(lab[np.newaxis], [sigma, sigma, sigma, 0], mode="reflect", truncate=4.0)[0] * 0.2
    assert np.array_equal(np.moveaxis(_smoothed_planes(lab, sigma, 0.2), 0, -1), theirs)


def test_kasao_segments_are_scikit_images_slic():
    from skimage.segmentation import slic

    from strokefmt.methods.kasao.segmentation import segment
    for img in _photos().values():
        labels, lab = segment(img)
        n = max(1, min(img.shape[0] * img.shape[1] // 60, 4000))
        theirs = slic(img, n_segments=n, compactness=5, sigma=0.5, convert2lab=True, start_label=0,
                      enforce_connectivity=True, channel_axis=-1)
        assert np.array_equal(labels, theirs)


def _bincount_moments(labels, lab):
    """The sums the moments kernels replace, as numpy.bincount takes them."""
    h, w = labels.shape
    flat = labels.ravel()
    n = flat.max() + 1
    yy, xx = np.divmod(np.arange(h * w, dtype=np.float64), w)
    xx, yy = xx + 0.5, yy + 0.5
    count = np.bincount(flat, minlength=n).astype(np.float64)
    cx, cy = np.bincount(flat, xx, n) / count, np.bincount(flat, yy, n) / count
    dx, dy = xx - cx[flat], yy - cy[flat]
    spread = [np.bincount(flat, v, n) for v in (dx * dx, dy * dy, dx * dy, *lab.reshape(-1, 3).T)]
    return count, cx, cy, np.stack(spread, axis=1)


def test_moment_sums_are_bincounts():
    from strokefmt.kernels import _native
    rng = np.random.default_rng(5)
    labels = rng.integers(0, 300, (130, 170)).astype(np.int64)
    lab = rng.normal(50, 20, (130, 170, 3))
    h, w = labels.shape
    count, cx, cy, spread = _bincount_moments(labels, lab)
    sums = np.empty((300, 3))
    _native.label_sums(labels, h, w, sums, 300)
    assert np.array_equal(sums[:, 0], count)
    assert np.array_equal(sums[:, 1] / count, cx) and np.array_equal(sums[:, 2] / count, cy)
    ours = np.empty((300, 6))
    _native.label_spread(labels, h, w, cx, cy, lab, ours, 300)
    assert np.array_equal(ours, spread)


def test_moment_kernels_refuse_labels_out_of_range():
    from strokefmt.kernels import _native
    labels = np.zeros((4, 4), np.int64)
    labels[2, 3] = 7
    with pytest.raises(ValueError, match="outside 0 .. n-1"):
        _native.label_sums(labels, 4, 4, np.empty((5, 3)), 5)


@pytest.mark.parametrize("shape", [(1, 5), (2, 3), (3, 1), (7, 9), (41, 37), (70, 33)])
@pytest.mark.parametrize("mode", ["reflect", "mirror"])
def test_gaussian_plane_is_scipys_to_the_bit(shape, mode):
    from scipy import ndimage

    from strokefmt.imaging.gaussian import gaussian_plane
    plane = np.random.default_rng(sum(shape)).normal(size=shape).astype(np.float32)
    for sigma in (0.5, 1.9, (0.0, 2.5), (3.3, 0.0)):
        assert np.array_equal(gaussian_plane(plane, sigma, mode), ndimage.gaussian_filter(plane, sigma, mode=mode))


def test_resize_down_is_scikit_images_resize():
    from skimage.transform import resize

    from strokefmt.imaging.gaussian import resize_down
    lum = np.random.default_rng(2).uniform(0, 1, (270, 481)).astype(np.float32)
    for shape in ((57, 100), (135, 240), (31, 400)):
        assert np.array_equal(resize_down(lum, shape), resize(lum, shape, anti_aliasing=True))


def test_resize_down_of_colour_is_scikit_images_too():
    from skimage.transform import resize

    from strokefmt.imaging.gaussian import resize_down
    rgb = np.random.default_rng(6).uniform(0, 1, (301, 451, 3)).astype(np.float32)
    for shape in ((64, 96), (301, 451), (400, 500)):
        assert np.array_equal(resize_down(rgb, shape), resize(rgb, shape, anti_aliasing=shape[0] < 301))


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_bilinear_samples_are_scipys_map_coordinates(dtype):
    from scipy import ndimage

    from strokefmt.imaging.sampling import sample_bilinear, sample_rgb
    rng = np.random.default_rng(7)
    for shape in ((1, 1), (1, 7), (5, 1), (40, 61)):
        img = rng.normal(size=shape + (3,)).astype(dtype)
        h, w = shape
        # inside, outside, on the pixel centres and edges, in float32 and float64 coordinates
        xs = np.concatenate([rng.uniform(-3, w + 3, 3000), np.arange(-1, w + 2) + 0.5, [0.0, w]])
        ys = np.concatenate([rng.uniform(-3, h + 3, 3000), np.zeros(w + 3) + 0.5, [h, 0.0]])
        for coords in (np.float64, np.float32):
            x, y = xs.astype(coords), ys.astype(coords)
            theirs = np.stack([ndimage.map_coordinates(img[..., c], [y - 0.5, x - 0.5], order=1, mode="nearest")
                               for c in range(3)], axis=1)
            assert np.array_equal(sample_rgb(img, x, y), theirs.clip(0, 1))
            assert np.array_equal(sample_bilinear(img[..., 2], x, y), theirs[:, 2])


def test_box_plane_is_scipys_uniform_filter():
    from scipy import ndimage

    from strokefmt.imaging.gaussian import box_plane
    rng = np.random.default_rng(8)
    # (the row pass runs eight rows at a time: 7, 9 and 225 rows leave a partial group)
    for shape in ((1, 1), (1, 9), (7, 1), (3, 4), (9, 300), (225, 400)):
        plane = rng.normal(size=shape).astype(np.float32)
        for size in (1, 4, 15, 31):
            assert np.array_equal(box_plane(plane, size), ndimage.uniform_filter(plane, size, mode="mirror"))
            double = plane.astype(np.float64) * np.pi
            for mode in ("mirror", "reflect"):
                assert np.array_equal(box_plane(double, size, mode), ndimage.uniform_filter(double, size, mode=mode))


@pytest.mark.parametrize("shape", [(2, 2), (3, 17), (28, 50), (225, 400), (600, 500)])
def test_compiled_lucas_kanade_warps_are_numpys_to_the_bit(shape):
    # csrc/ilk.c against the numpy warps it replaces (strokefmt/imaging/flow.py, _ilk_numpy), on planes from
    # the smallest it takes to past a quarter megapixel (where its box means run on every core)
    from strokefmt.imaging.flow import _ilk, _ilk_numpy
    rng = np.random.default_rng(sum(shape))
    h, w = shape
    y, x = np.mgrid[0:h, 0:w]
    reference = (0.5 + 0.4 * np.sin(x / 7.0) * np.cos(y / 5.0) + 0.05 * rng.random(shape)).astype(np.float32)
    moving = np.roll(reference, (1, 2), axis=(0, 1)) * np.float32(0.97)
    flow = rng.normal(0, 0.5, (2, h, w)).astype(np.float32)
    ours = _ilk(reference, moving, flow, 7, 3)
    assert ours.dtype == np.float32 and np.array_equal(ours, _ilk_numpy(reference, moving, flow, 7, 3))
    assert flow is not ours and np.abs(ours).max() > 0  # the flow given is left as it was, and it moved


def test_compiled_lucas_kanade_refuses_planes_it_cannot_warp():
    from strokefmt.kernels import _native
    plane = np.zeros((1, 5), np.float32)
    with pytest.raises(ValueError, match="under 2 x 2"):
        _native.ilk_warp(plane, plane, np.zeros((2, 1, 5), np.float32), 1, 5, 7, 1)
    square = np.zeros((4, 4), np.float32)
    with pytest.raises(ValueError, match="flow: expected 32 items"):
        _native.ilk_warp(square, square, np.zeros((2, 2, 4), np.float32), 4, 4, 7, 1)


def test_a_gaussian_of_some_rows_is_those_rows_of_the_whole():
    from strokefmt.imaging.gaussian import gaussian_plane
    rng = np.random.default_rng(5)
    plane = rng.random((70, 33)).astype(np.float32)
    rows = rng.random(70) < 0.3
    whole, some = gaussian_plane(plane, (2.5, 1.5), "mirror"), gaussian_plane(plane, (2.5, 1.5), "mirror", rows=rows)
    assert np.array_equal(some[rows], whole[rows]) and not some[~rows].any()


@pytest.mark.parametrize("name, scale, sigma, min_size", [("astronaut", 30, 0.8, 40), ("coffee", 100, 0.5, 10),
                                                          ("camera", 1, 0.8, 20), ("chelsea", 300, 1.5, 60)])
def test_felzenszwalb_labels_are_scikit_images(name, scale, sigma, min_size):
    from skimage import data, segmentation

    from strokefmt.imaging.graph_segments import felzenszwalb
    image = getattr(data, name)()
    image = image.astype(np.float32) / 255 if image.ndim == 3 else image / 255.0
    ours = felzenszwalb(image, scale, sigma, min_size)
    theirs = segmentation.felzenszwalb(image, scale=scale, sigma=sigma, min_size=min_size,
                                       channel_axis=-1 if image.ndim == 3 else None)
    assert ours.max() > 20 and np.array_equal(ours, theirs)


def test_felzenszwalb_of_a_line_and_a_pixel():
    from skimage import segmentation

    from strokefmt.imaging.graph_segments import felzenszwalb
    for shape in ((1, 9, 3), (9, 1, 3), (1, 1, 3), (2, 2, 1)):
        image = np.random.default_rng(3).random(shape)
        assert np.array_equal(felzenszwalb(image, 10, 0.8, 2), segmentation.felzenszwalb(image, 10, 0.8, 2))


def test_the_guided_filter_on_compiled_box_means_is_its_scipy_formula():
    # He, Sun and Tang's Algorithm 1 with scipy's box means (mode reflect), to the bit, for one and three planes
    from scipy import ndimage

    from strokefmt.imaging.guided import GuidedFilter
    rng = np.random.default_rng(11)
    guide = rng.random((70, 90)) * 255
    smooth = GuidedFilter(guide, 6, 25.0)
    for source in (rng.random((70, 90)) * 255, rng.random((70, 90, 3)) * 255):
        def box(a):
            return ndimage.uniform_filter(a, (13, 13) + (1,) * (a.ndim - 2), mode="reflect")
        g = guide[..., None] if source.ndim == 3 else guide
        mean_g, mean_p = box(guide), box(source)
        mg = mean_g[..., None] if source.ndim == 3 else mean_g
        var_g = box(guide * guide) - mean_g ** 2
        a = (box(g * source) - mg * mean_p) / ((var_g[..., None] if source.ndim == 3 else var_g) + 25.0)
        b = mean_p - a * mg
        assert np.array_equal(smooth(source), box(a) * g + box(b))
