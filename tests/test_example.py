"""Example-based painting (Guo et al. 2006): segmentation, fusion."""

import numpy as np
import pytest
from click.testing import CliRunner

from strokefmt.methods.guo import fusion
from strokefmt.methods.guo.segment import segment


def test_fusion_keeps_y_cb_cr_in_range_for_every_input():
    yp = np.linspace(0, 255, 511)
    ye = np.linspace(0, 255, 86)
    ybar_e = np.linspace(0, 255, 86)
    YP, YE, YBE = np.meshgrid(yp, ye, ybar_e, indexing="ij")
    painted = np.stack([YE, np.zeros_like(YE), np.full_like(YE, 255)], axis=-1)
    photo_mean = np.stack([YP, np.full_like(YP, 255), np.zeros_like(YP)], axis=-1)
    out = fusion.fuse_ycbcr(painted, photo_mean, YBE)
    assert out[..., 0].min() >= 0 and out[..., 0].max() <= 255
    assert out[..., 1].min() >= 0 and out[..., 1].max() <= 255 and out[..., 2].min() >= 0 and out[..., 2].max() <= 255
    # the paper's formula without the bound on the deviation does overflow: a white pixel in a cluster
    # painted black on average, where the photo is near white
    m_e = fusion.K * np.sin(np.pi / 2 * np.minimum(YP, 255 - YP) / 255)
    raw = m_e * (YE - YBE) + YP
    assert raw.max() > 255 and raw.min() < 0
    # and within the bound the clip changes nothing
    inside = np.abs(YE - YBE) <= fusion.deviation_bound()
    assert np.allclose(out[..., 0][inside], raw[inside])
    assert fusion.deviation_bound() == pytest.approx(231.91, abs=0.01)


def test_fusion_takes_the_photos_light_and_a_fifth_of_the_brush_hue():
    rng = np.random.default_rng(0)
    photo = rng.random((20, 30, 3))
    labels = (np.arange(30)[None, :] >= 15).astype(int).repeat(20, axis=0)
    flat = np.broadcast_to([0.9, 0.5, 0.2], (20, 30, 3))
    fused = fusion.fuse(flat, photo, labels)
    f, p, e = fusion.rgb_to_ycbcr(fused), fusion.rgb_to_ycbcr(photo), fusion.rgb_to_ycbcr(np.array(flat))
    for side in (0, 1):
        m = labels == side
        # a flat painting has no deviation: Y is the cluster's mean Y of the photo
        assert np.allclose(f[m][:, 0], p[m][:, 0].mean(), atol=0.6)  # (the clip to the RGB cube moves it a little)
        assert np.allclose(f[m][:, 1], 0.2 * e[m][:, 1] + 0.8 * p[m][:, 1].mean(), atol=0.6)


def blocks_image():
    rng = np.random.default_rng(1)
    img = np.zeros((90, 120, 3))
    truth = np.zeros((90, 120), int)
    img[:] = (0.3, 0.5, 0.9)  # sky
    img[50:] = (0.2, 0.6, 0.2)  # field
    truth[50:] = 1
    img[60:80, 20:50] = (0.8, 0.2, 0.1)  # a red house
    truth[60:80, 20:50] = 2
    return np.clip(img + rng.normal(0, 0.03, img.shape), 0, 1), truth


def test_mean_shift_then_merging_finds_the_regions():
    img, truth = blocks_image()
    regions, clusters, lab = segment(img)
    assert clusters.max() + 1 >= regions.max() + 1
    assert regions.max() + 1 == 3
    for t in range(3):
        values, counts = np.unique(regions[truth == t], return_counts=True)
        assert counts.max() > 0.97 * counts.sum()  # each true region is one region
    # a label image from the user replaces the merging
    user = (np.arange(120)[None, :] // 60).repeat(90, axis=0) * 7
    regions, _, _ = segment(img, user_labels=user)
    assert (regions == user // 7).all()
    with pytest.raises(Exception, match="the label image is 120 x 45, the photo 120 x 90"):
        segment(img, user_labels=user[:45])


@pytest.mark.parametrize("name", ["astronaut", "coffee", "hubble_deep_field"])
def test_compiled_mean_shift_finds_scikit_learns_modes(name):
    from skimage import color, data, transform
    from sklearn.cluster import MeanShift

    from strokefmt.methods.guo.meanshift import mean_shift_modes
    small = color.rgb2lab(transform.resize(getattr(data, name)()[..., :3] / 255, (96, 96), anti_aliasing=True))
    yy, xx = np.mgrid[0:96, 0:96]
    features = np.column_stack([small.reshape(-1, 3) / 8.0, xx.ravel() / 12.0, yy.ravel() / 12.0])
    seeds = np.unique(np.round(features / 2.0) * 2.0, axis=0)  # as segment.mean_shift_clusters seeds it
    expected = MeanShift(bandwidth=1.0, seeds=seeds, cluster_all=True).fit(features).cluster_centers_
    modes = mean_shift_modes(features, seeds, 1.0)
    assert modes.shape == expected.shape and len(modes) > 30  # the same modes, strongest first
    assert np.abs(modes - expected).max() < 1e-12  # summed in another order


def test_structure_tensor_is_scikit_images():
    from skimage import data, feature

    from strokefmt.imaging.directions import structure_tensor
    grey = data.camera()[::2, ::3] / 255.0
    expected = feature.structure_tensor(grey, sigma=1.5, order="rc")
    assert all(np.array_equal(a, b) for a, b in zip(structure_tensor(grey, 1.5), expected))


def test_nearest_modes_are_the_matrix_products_argmin():
    from skimage import data, transform

    from strokefmt.imaging.lab import image_lab
    from strokefmt.methods.guo.meanshift import nearest_modes
    lab = image_lab(transform.resize(data.chelsea() / 255, (300, 451)).astype(np.float32))
    centres = np.random.default_rng(0).uniform([0, -8, -8, 0, 0], [12, 8, 8, 8, 6], (60, 5)).astype(np.float32)
    scale, hs = 96 / 451, 12.0
    ry, rx = np.mgrid[0:300, 0:451]
    f = np.column_stack([lab.reshape(-1, 3) / 8.0, (rx.ravel() + 0.5) * scale / hs,
                         (ry.ravel() + 0.5) * scale / hs]).astype(np.float32)
    c2 = (centres ** 2).sum(axis=1)
    expected = (c2[None, :] - 2 * f @ centres.T).argmin(axis=1).reshape(300, 451)
    assert np.array_equal(nearest_modes(lab, centres, c2, np.float32(8.0), scale, hs), expected)


def test_render_fuse_option(tmp_path):
    from strokefmt import encode
    from strokefmt.imaging.imageio import read_image, write_image
    from strokefmt.ops.grid import grid
    from strokefmt_tools.render import main
    img, truth = blocks_image()
    photo, labels = tmp_path / "photo.png", tmp_path / "labels.png"
    write_image(str(photo), np.dstack([img, np.ones(img.shape[:2])]).astype(np.float32), blend="srgb")
    write_image(str(labels), np.dstack([np.repeat(truth[..., None] / 2.0, 3, 2), np.ones(truth.shape)]).astype(np.float32),
                blend="srgb")
    p = grid(120, 90, spacing=4)
    p.strokes["r"], p.strokes["g"], p.strokes["b"] = 0.9, 0.9, 0.9
    (tmp_path / "p.strokes").write_bytes(encode(p.header, p.strokes))
    out = tmp_path / "fused.png"
    result = CliRunner().invoke(main, [str(tmp_path / "p.strokes"), "-o", str(out), "--fuse", str(photo),
                                       "--fuse-labels", str(labels), "--width", 240])
    assert result.exit_code == 0, result.stderr
    got = fusion.rgb_to_ycbcr(read_image(str(out))[..., :3].astype(np.float64))
    want = fusion.rgb_to_ycbcr(img)
    big_truth = truth.repeat(2, axis=0).repeat(2, axis=1)
    for t in range(3):
        # measured here: within 1.5 levels of the photo's mean luminance of each region
        assert abs(got[big_truth == t][:, 0].mean() - want[truth == t][:, 0].mean()) < 2.5
    result = CliRunner().invoke(main, [str(tmp_path / "p.strokes"), "-o", str(out), "--fuse", str(photo),
                                       "--fuse-labels", str(tmp_path / "p.strokes")])
    assert result.exit_code == 1 and "p.strokes" in result.stderr


@pytest.mark.parametrize("phi", [0, 30, 60, 90, 135])
def test_compass_finds_the_orientation_of_stripes(phi):
    from skimage import color

    from strokefmt.methods.guo.direction import compass
    rows, xs = np.mgrid[0:96, 0:96]
    t = np.radians(phi)
    phase = (-np.sin(t) * xs - np.cos(t) * rows) / 12.0  # stripes along phi (degrees CCW as displayed)
    img = np.where(np.sin(2 * np.pi * phase) > 0, 0.9, 0.2)[..., None] * np.array([1, 0.8, 0.5])
    angles, responses = compass(color.rgb2lab(img), (0, 0, 96, 96), 16)
    error = np.abs((angles - phi + 90) % 180 - 90)
    # measured here: interior cells within 3.75 degrees, border cells (their windows clipped) within 11.3
    assert error[1:-1, 1:-1].max() < 4 and np.median(error) < 4 and error.max() < 12
    assert (responses > 0.5).all()


def test_rbf_reproduces_the_key_tangents_and_is_smooth_between(tmp_path):
    from strokefmt.methods.guo.curves import read_curves, sample_curves
    from strokefmt.methods.guo.direction import rbf_field
    path = tmp_path / "curves.txt"
    path.write_text("# a horizontal line above, a rising diagonal below\n0,10 100,10\n\n0,90 100,40  # up\n")
    points, angles = sample_curves(read_curves(str(path)), 5.0)
    assert set(np.round(angles, 6)) == {0.0, round(float(np.degrees(np.arctan2(50, 100))), 6)}
    at = rbf_field(points, angles, points)
    assert np.abs((at - angles + 90) % 180 - 90).max() < 1e-6  # exact at the curves
    # between them the direction turns smoothly from one to the other
    column = np.column_stack([np.full(41, 50.0), np.linspace(10, 65, 41)])
    between = rbf_field(points, angles, column)
    assert np.all(np.diff(between) >= -1e-6) and between[0] == pytest.approx(0, abs=1e-6)
    assert np.abs(np.diff(between)).max() < 3


def test_curves_file_errors(tmp_path):
    from strokefmt.format.errors import StrokeError
    from strokefmt.methods.guo.curves import read_curves
    bad = tmp_path / "bad.txt"
    bad.write_text("0,0 10,10\n5,5 x,3\n")
    with pytest.raises(StrokeError, match=r"line 2: 'x,3' is not a point x,y"):
        read_curves(str(bad))
    bad.write_text("3,3 3,3\n")
    with pytest.raises(StrokeError, match="line 1: a curve needs two distinct points"):
        read_curves(str(bad))
    with pytest.raises(StrokeError, match="no such file"):
        read_curves(str(tmp_path / "none.txt"))
    svg = tmp_path / "c.svg"
    svg.write_text('<svg xmlns="http://www.w3.org/2000/svg"><path d="M 10 10 C 40 0, 60 0, 90 10 l 0 30"/>'
                   '<polyline points="0,50 50,60 100,50"/></svg>')
    curves = read_curves(str(svg))
    assert len(curves) == 2 and curves[0][0].tolist() == [10, 10] and curves[0][-1].tolist() == [90, 40]


def test_direction_synthesis_copies_the_sample_structure():
    from strokefmt.methods.guo.direction import idw, synthesize
    # a sample of rows alternating 0 and 90 degrees: the synthesized field alternates by rows too
    sample = np.zeros((6, 6))
    sample[1::2] = 90
    out = synthesize(sample, 10, 12, seed=1)
    assert set(np.round(out.ravel()) % 180) <= {0, 90}
    rows = np.round(out[:, 0]) % 180
    assert (rows[1:] != rows[:-1]).all()  # alternating, as in the sample
    assert (out == out[:, :1]).all()
    assert (synthesize(sample, 10, 12, seed=1) == out).all()
    # seeds between the grid centres: inverse-distance weights of the nearby centres
    grid = np.array([[0.0, 20.0], [40.0, 60.0]])
    at = idw(grid, (0, 0), 10.0, np.array([[5.0, 5.0], [10.0, 5.0]]))
    assert at[0] == pytest.approx(0, abs=1e-6) and 0 < at[1] < 20


def _fused_flat_painting(photo, labels, soften=None):
    """The fusion of a flat mid-grey painting with ``photo``: what the photo's cluster means become."""
    painted = np.full_like(photo, 0.5)
    f = fusion.Fusion(photo, labels, painted, soften=soften)
    h, w = labels.shape
    return f.apply(painted, 0, 0, w, h)


def test_fusion_leaves_no_seam_where_clusters_cut_a_smooth_gradient():
    """A sky that brightens left to right, cut into six clusters: with the hard cluster means (soften 0) the
    fused image steps at each cut; smoothed along the photo's edges (1.5 % of the diagonal) it does not."""
    h, w = 150, 300
    photo = np.dstack([np.tile(np.linspace(0.3, 0.7, w), (h, 1))] * 3)
    labels = (np.arange(w)[None, :] // 50).astype(np.int64).repeat(h, 0)  # six bands, as mean shift cuts a sky
    hard = _fused_flat_painting(photo, labels, soften=0)
    soft = _fused_flat_painting(photo, labels)
    step = lambda img: float(np.abs(np.diff(img[:, 10:-10, 0], axis=1)).max())  # noqa: E731
    assert step(hard) > 0.04
    assert step(soft) < 0.01


def test_fusion_casts_no_halo_around_a_small_bright_spot():
    """A bright star (its own cluster) on a dark sky: the sky a few pixels from the star keeps the sky's mean
    (a Gaussian blur of the means lifted a ring around it: the bull's-eye halos), and the star stays bright."""
    h = w = 81
    photo = np.full((h, w, 3), 0.08)
    yy, xx = np.mgrid[0:h, 0:w]
    star = (yy - 40) ** 2 + (xx - 40) ** 2 <= 4
    photo[star] = 0.95
    labels = star.astype(np.int64)
    fused = _fused_flat_painting(photo, labels, soften=6)
    ring = ((yy - 40) ** 2 + (xx - 40) ** 2 >= 16) & ((yy - 40) ** 2 + (xx - 40) ** 2 <= 64)
    far = _fused_flat_painting(photo, labels, soften=0)[0, 0, 0]
    assert np.abs(fused[ring][:, 0] - far).max() < 0.02
    assert fused[40, 40, 0] > 0.8


def test_grounding_shows_no_blocks_in_a_flat_sky():
    """A nearly flat sample with slow shading across it (a brightening of 0.1) and fine grain: quilted over a
    large region, the result has the grain but no shading at the scale of the blocks (what showed their
    rectangles), and no step along the block grid."""
    from scipy import ndimage

    from strokefmt.methods.guo.quilt import quilt
    rng = np.random.default_rng(0)
    yy, xx = np.mgrid[0:48, 0:48] / 48
    sample = 0.5 + 0.1 * (xx + yy) / 2
    sample = np.dstack([sample] * 3) + rng.normal(0, 0.02, (48, 48, 3))
    out = quilt(sample, 200, 200, block=24, seed=1)
    assert out.std() > 0.01  # the grain is there
    slow = ndimage.gaussian_filter(out[..., 0], 6)
    assert slow.std() < 0.0015  # measured 0.0005; quilting the sample itself, with feathered overlaps: 0.0035
    profile = np.abs(np.diff(slow.mean(axis=0)))
    assert profile.max() < 0.0002  # measured 0.00006; before: 0.00065


def test_fusion_for_a_clusters_own_spread_keeps_the_range_and_is_the_papers_at_the_bound():
    rng = np.random.default_rng(4)
    yp, ye, ybe = rng.uniform(0, 255, (3, 200_000))
    spread = rng.uniform(0.5, 300, 200_000)
    painted = np.stack([ye, np.zeros_like(ye), np.full_like(ye, 255)], axis=-1)
    photo_mean = np.stack([yp, np.full_like(yp, 255), np.zeros_like(yp)], axis=-1)
    out = fusion.fuse_ycbcr(painted, photo_mean, ybe, spread=spread)
    assert out[..., 0].min() >= 0 and out[..., 0].max() <= 255
    paper = fusion.fuse_ycbcr(painted, photo_mean, ybe)
    at_bound = fusion.fuse_ycbcr(painted, photo_mean, ybe, spread=np.full_like(yp, fusion.deviation_bound()))
    assert np.allclose(paper, at_bound)


def _dark_sky(flecks: bool):
    """A flat dark sky (Y about 15) painted with brush texture of RMS about 20 levels, and a few white flecks."""
    rng = np.random.default_rng(1)
    h, w = 80, 120
    photo = np.full((h, w, 3), 0.06)
    painted = np.clip(0.3 + rng.normal(0, 0.08, (h, w, 1)) * np.ones(3), 0, 1)
    if flecks:
        painted[rng.random((h, w)) < 0.002] = 1.0
    return photo, np.zeros((h, w), np.int64), painted


def test_a_dark_sky_shows_its_brushwork_and_no_snow():
    """The paper's gain on a sky at Y = 15 is k sin(pi/2 15/255) = 0.065: the brushwork all but vanishes.  Fused
    for its own brushes' spread it shows several times as strongly, and a white fleck of the painting stays
    within SNOW_MARGIN of the lightest the photo has near it."""
    photo, labels, painted = _dark_sky(flecks=True)
    h, w = labels.shape
    ours = fusion.Fusion(photo, labels, painted).apply(painted, 0, 0, w, h)
    y = fusion.rgb_to_ycbcr(ours)[..., 0]
    pe, pp = fusion.rgb_to_ycbcr(painted), fusion.rgb_to_ycbcr(photo)
    mean = fusion.cluster_means(pe[..., :1], labels)[labels][..., 0]
    paper = fusion.fuse_ycbcr(pe, fusion.cluster_means(pp, labels)[labels], mean)[..., 0]
    assert y.std() > 3 * paper.std()
    assert y.max() <= pp[..., 0].max() + fusion.SNOW_MARGIN + 0.6  # (+ the 8-bit rounding of the RGB)


def test_a_star_merged_into_the_skys_cluster_keeps_its_light():
    """Mean shift merges small stars into the night sky's cluster, whose mean replaced them; a pixel far beyond
    its cluster's spread keeps its own light (fusion.outliers), the sky's ordinary pixels take the brushes'."""
    rng = np.random.default_rng(3)
    h, w = 60, 90
    photo = np.clip(0.06 + rng.normal(0, 0.005, (h, w, 1)) * np.ones(3), 0, 1)
    stars = [(10, 20), (30, 70), (50, 45)]
    for y, x in stars:
        photo[y, x] = 0.9
    labels = np.zeros((h, w), np.int64)  # the stars in the sky's cluster
    fused = _fused_flat_painting(photo, labels, soften=0)
    for y, x in stars:
        assert fused[y, x].mean() > 0.8
    sky = np.ones((h, w), bool)
    for y, x in stars:
        sky[y, x] = False
    assert abs(fused[sky].mean() - photo[sky].mean()) < 0.01
    assert (fusion.outliers(fusion.rgb_to_ycbcr(photo)[..., 0], labels)[sky] == 0).mean() > 0.95


def _cut_mask_reference(error, overlap: int, left: bool, top: bool) -> np.ndarray:
    """Where a new block keeps what was laid before, in numpy: left of the least-error path through its left
    overlap, above the one through its top overlap (Efros and Freeman's dynamic programme, the first least
    cost on ties); the compiled quilting's reference (the test below)."""
    n = error.shape[0]
    keep = np.zeros(error.shape, bool)
    if left:
        keep |= np.arange(error.shape[1])[None, :] < _min_cut_reference(error[:, :overlap])[:, None]
    if top:
        keep |= np.arange(n)[:, None] < _min_cut_reference(error[:overlap, :].T)[None, :]
    return keep


def _min_cut_reference(error):
    rows, cols = error.shape
    cost = error.copy()
    for r in range(1, rows):
        above = np.concatenate([[np.inf], cost[r - 1], [np.inf]])
        cost[r] += np.minimum(np.minimum(above[1:-1], above[:-2]), above[2:])
    path = np.empty(rows, np.int64)
    path[-1] = np.argmin(cost[-1])
    for r in range(rows - 2, -1, -1):
        lo, hi = max(0, path[r + 1] - 1), min(cols, path[r + 1] + 2)
        path[r] = lo + np.argmin(cost[r, lo:hi])
    return path


def _quilt_reference(sample, h, w, block, candidates, seed, needed):
    """Image quilting as it was written in numpy and scipy, a block at a time: what the compiled quilting
    must give to the bit."""
    from scipy import ndimage

    rng = np.random.default_rng(seed)
    sh, sw = sample.shape[:2]
    overlap = max(2, block // 4)
    mean = sample.reshape(-1, 3).mean(axis=0)
    detail = sample - ndimage.gaussian_filter(sample, (block / 4, block / 4, 0), mode="reflect")
    out = np.zeros((h + block, w + block, 3))
    laid = np.zeros((h + block, w + block), bool)
    iy, ix = np.mgrid[0:block, 0:block]
    for y in range(0, h, block - overlap):
        for x in range(0, w, block - overlap):
            if needed is not None and not needed[y:y + block, x:x + block].any():
                continue
            region, known = out[y:y + block, x:x + block], laid[y:y + block, x:x + block]
            ys, xs = rng.integers(0, sh - block + 1, candidates), rng.integers(0, sw - block + 1, candidates)
            windows = detail[ys[:, None, None] + iy, xs[:, None, None] + ix]
            costs = (((windows - region) ** 2).sum(axis=3) * known).sum(axis=(1, 2))
            k = int(np.argmin(costs)) if known.any() else 0
            piece = detail[ys[k]:ys[k] + block, xs[k]:xs[k] + block]
            keep = _cut_mask_reference(((piece - region) ** 2).sum(axis=2), overlap, x > 0, y > 0) & known
            weight = ndimage.uniform_filter(np.where(keep, 0.0, 1.0), 3, mode="nearest")[..., None]
            weight = np.where(known[..., None], weight, 1.0)
            out[y:y + block, x:x + block] = weight * piece + (1 - weight) * region
            laid[y:y + block, x:x + block] = True
    return mean + out[:h, :w]


def test_compiled_quilting_is_the_numpy_quilting_to_the_bit():
    from skimage import data

    from strokefmt.methods.guo.quilt import quilt
    rng = np.random.default_rng(4)
    photo = data.astronaut()[100:150, 200:260] / 255.0
    noise = rng.uniform(0, 1, (40, 40, 3))
    needed = rng.uniform(0, 1, (97, 131)) > 0.97
    for sample, h, w, block, seed, mask in ((photo, 90, 130, 24, 0, None), (noise, 97, 131, 16, 1, needed),
                                           (photo, 33, 41, 8, 2, None)):
        ours = quilt(sample, h, w, block=block, seed=seed, needed=mask)
        assert np.array_equal(ours, _quilt_reference(sample, h, w, block, 24, seed, mask))


def _compass_reference(labels, x0, y0, cell, rows, cols, stride, radius, orientations, bins):
    """The compass operator of one grid written out in Python floats, as the compiled one computes it."""
    import math
    r, sigma, n_or = math.ceil(radius), radius / 2.0, orientations
    thetas = [math.radians(o * 180.0 / n_or) for o in range(n_or)]
    ct, st = np.cos(thetas), np.sin(thetas)
    angles, responses = np.zeros((rows, cols)), np.zeros((rows, cols))
    for gy in range(rows):
        for gx in range(cols):
            best, best_t = -1.0, 0.0
            for py in range(y0 + gy * cell, y0 + (gy + 1) * cell, stride):
                for px in range(x0 + gx * cell, x0 + (gx + 1) * cell, stride):
                    chis = []
                    for o in range(n_or):
                        left, right = [0.0] * bins, [0.0] * bins
                        for dy in range(-r, r + 1):
                            for dx in range(-r, r + 1):
                                yy, xx, d2 = py + dy, px + dx, dx * dx + dy * dy
                                if not (0 <= yy < labels.shape[0] and 0 <= xx < labels.shape[1]) or d2 == 0 \
                                        or d2 > radius * radius:
                                    continue
                                wgt = math.exp(-d2 / (2 * sigma * sigma))
                                side = ct[o] * -dy - st[o] * dx
                                if side > 0:
                                    left[labels[yy, xx]] += wgt
                                elif side < 0:
                                    right[labels[yy, xx]] += wgt
                        sl, sr, chi = sum(left), sum(right), 0.0
                        if sl > 0 and sr > 0:
                            for p, q in zip(left, right):
                                p, q = p / sl, q / sr
                                if p + q > 0:
                                    chi += (p - q) * (p - q) / (p + q)
                        chis.append(chi)
                    for o in range(n_or):
                        if chis[o] > best:
                            a, c = chis[(o - 1) % n_or], chis[(o + 1) % n_or]
                            denom = a - 2 * chis[o] + c
                            best, best_t = chis[o], (o + (0.5 * (a - c) / denom if denom < 0 else 0.0)) * math.pi / n_or
            angles[gy, gx], responses[gy, gx] = best_t, max(best, 0.0) / 2.0
    return angles, responses


def test_compiled_compass_is_its_definition_to_the_bit():
    from strokefmt.kernels import _native
    rng = np.random.default_rng(9)
    labels = (np.add.outer(np.arange(30) // 5, np.arange(41) // 7) % 3).astype(np.int32)
    labels[rng.uniform(size=labels.shape) > 0.9] = 2  # speckle
    th = np.radians(np.arange(12) * 180.0 / 12)
    angles, responses = np.zeros((3, 4)), np.zeros((3, 4))
    _native.compass(labels, 30, 41, 3, 2, 8, 3, 4, 3, 4.0, np.cos(th), np.sin(th), 12, 3, angles, responses, 2)
    expected = _compass_reference(labels, 3, 2, 8, 3, 4, 3, 4.0, 12, 3)
    assert np.array_equal(angles, expected[0]) and np.array_equal(responses, expected[1])
    assert (responses > 0).all()


@pytest.mark.parametrize("seed", range(8))
def test_compiled_direction_synthesis_is_the_numpy_one_to_the_bit(seed):
    # csrc/synthesis.c against direction._synthesized: the same distances (numpy's pairwise sums) and the same
    # draws of the same generator (Generator.integers), ties included (angles on a 45-degree lattice)
    from strokefmt.methods.guo import direction
    rng = np.random.default_rng(100 + seed)
    sr, sc = (int(v) for v in rng.integers(1, 12, 2))
    angles = rng.random((sr, sc)) * 180
    if seed % 2:
        angles = np.round(angles / 45) * 45
    rows, cols, radius = int(rng.integers(1, 30)), int(rng.integers(1, 30)), 1 + seed % 3
    ours = direction.synthesize(angles, rows, cols, radius=radius, seed=seed)
    sample = direction.to_vectors(angles)
    offsets = [(dy, dx) for dy in range(-radius, 1) for dx in range(-radius, radius + 1) if dy < 0 or dx < 0]
    padded = np.full((sr + 2 * radius, sc + 2 * radius, 2), np.nan)
    padded[radius:radius + sr, radius:radius + sc] = sample
    cand = np.stack([padded[radius + dy:radius + dy + sr, radius + dx:radius + dx + sc] for dy, dx in offsets],
                    axis=2).reshape(sr * sc, len(offsets), 2)
    reference = direction._synthesized(np.zeros((rows, cols, 2)), cand, sample.reshape(-1, 2), offsets,
                                       np.random.default_rng(seed), 0.1)
    assert np.array_equal(ours, direction.to_degrees(reference))


def test_a_fused_render_at_the_photos_size_draws_once_and_gives_the_banded_bytes(tmp_path, monkeypatch):
    # at the photo's size the fusion's own render is the image: it is written as it is, and its bytes are
    # those of drawing the image again in bands
    from strokefmt import encode
    from strokefmt.imaging.imageio import write_image
    from strokefmt.ops.grid import grid
    from strokefmt_tools.render import main
    img, truth = blocks_image()
    photo = tmp_path / "photo.png"
    write_image(str(photo), np.dstack([img, np.ones(img.shape[:2])]).astype(np.float32), blend="srgb")
    p = grid(img.shape[1], img.shape[0], spacing=4)
    p.strokes["r"], p.strokes["g"], p.strokes["b"] = 0.8, 0.7, 0.6
    (tmp_path / "p.strokes").write_bytes(encode(p.header, p.strokes))
    import strokefmt.render.compose as compose
    drawn = []
    real = compose.render_pixels
    monkeypatch.setattr(compose, "render_pixels", lambda *a, **k: drawn.append(a[4]) or real(*a, **k))
    once, banded = tmp_path / "once.png", tmp_path / "banded.png"
    assert CliRunner().invoke(main, [str(tmp_path / "p.strokes"), "-o", str(once), "--fuse", str(photo)]).exit_code == 0
    assert len(drawn) == 1
    assert CliRunner().invoke(main, [str(tmp_path / "p.strokes"), "-o", str(banded), "--fuse", str(photo),
                                     "--band-rows", "16"]).exit_code == 0
    assert len(drawn) > 3 and once.read_bytes() == banded.read_bytes()


def test_compiled_piece_neighbours_are_the_numpy_ones():
    # csrc/pieces.c against segment._numpy_neighbours: the longest border, non-small neighbours first, then
    # the lowest label; on label images from a line to past the hash table's first size
    from strokefmt.methods.guo import segment as seg
    rng = np.random.default_rng(4)
    for shape, labels in [((1, 30), 5), ((30, 1), 5), ((7, 9), 3), ((40, 50), 60), ((300, 200), 900)]:
        image = rng.integers(0, labels, shape)
        if shape[0] > 100:
            image = np.repeat(np.repeat(image[::10, ::10], 10, 0), 10, 1)  # blocks, with long borders
        small = rng.random(labels) < 0.5
        assert np.array_equal(seg._compiled_neighbours(image, small), seg._numpy_neighbours(image, small))
    assert np.array_equal(seg._compiled_neighbours(np.zeros((3, 3), np.int64), np.array([True])), [-1])
