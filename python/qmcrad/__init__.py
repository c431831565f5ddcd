"""qmcrad: quasi-Monte Carlo radiosity, from Python.

The C++ libraries as the tools use them, with numpy arrays in and out. The same settings
give the same numbers as the tools, bit for bit:

    import qmcrad
    pts = qmcrad.sequence("sobol-owen", 1024, 4, seed=7)     # == qmcrad-seq's points
    d = qmcrad.discrepancy(pts, "l2star")                     # == qmcrad-seq --discrepancy
    scene = qmcrad.load_scene("data/scenes/cornell-box/scene.toml")
    sol = qmcrad.solve(scene, paths=100000)                   # == qmcrad-preprocess
    img, stats = qmcrad.render(scene, sol, spp=4)             # == qmcrad-render
    qmcrad.write_image(img, "box.exr")

Functions
---------
sequence(name, count, dims, start=0, seed=0, points=0, padding="none")
    count x dims float64 array: points start .. start+count-1 of the sequence `name`
    (sequences() lists them; qmcrad-seq --list). points: Hammersley's N (default
    start + count). A seed that changes nothing is refused (ValueError), as by qmcrad-seq.
discrepancy(points, kind="l2star")
    The L2-star ("l2star", Warnock's formula) or star ("star") discrepancy of an (N, dims)
    array of points in [0, 1)^dims.
replicate_seed(name, seed, replicate, replicates, points, dims), walk_dimensions(bounces)
    The seed of replicate r of R as qmcrad-preprocess --replicates and qmcrad-study make it
    (seed + r, or for lcg/icg disjoint stretches of points x dims), and a walk's dimensions
    (2M + 4).
load_scene(path) -> Scene
    A scene file (.toml) or a mesh (.obj, .ply, .off, .stl, .gltf, .glb). Scene has the
    arrays vertices (V, 3), triangles (T, 3), triangle_material (T,), area (T,), normals
    (T, 3), emissive_triangles, and the lists materials, light_sources, lights (per kind of
    emitter, as qmcrad-preprocess --json), cameras, warnings.
solve(scene, *, paths=None, quality=None, sequence="sobol", seed=0, bounces=None, termination="roulette",
      layout="path", refine=None, refine_tolerance=0.02, max_elements=0, refine_paths=0,
      max_level=6, replicates=1, epsilon=0, delta_n=1000, window=2, target_error=0,
      weight_window=..., analytic=False, analytic_reflectance=None, analytic_emission=None,
      cluster=None, threads=0) -> Solution
    The particle pass with qmcrad-preprocess's settings and defaults (paths None: the
    quality level's, else 100000; refine None: "auto", or "none" with replicates; bounces
    None: the walk's default M; cluster None: 16 hits a cluster, none when analytic, 0 none,
    as --cluster; threads 0: every core;
    the result does not depend on it). Solution has per-element arrays area, triangle,
    emitted, reflected, reflected_back, radiance (emitted + reflected), irradiance (W/m^2
    per channel), illuminance (lux), the run's figures (a dict: qmcrad-preprocess --json's
    keys), photometry(scene), errors(reference=None) (against the analytic solution, or a
    reference solution), save(path) (a .qrs file qmcrad-render reads).
read_solution(path) -> Solution
    A solution file written by qmcrad-preprocess (its figures are empty).
render(scene, solution, camera=None, *, width=0, height=0, quality=None, spp=None, gather=None,
       max_spp=None, pixel_error=None, light_samples=None, portal_samples=None, sky_samples=None, light_choice="auto",
       pixel_samples="owen-sobol",
       quantity="radiance", neighbours=True, smooth=False, crease_angle=30,
       background=(0, 0, 0), seed=0, threads=0) -> (image, stats)
    The gather pass with qmcrad-render's settings: image is a (height, width, 3) float32
    array of linear radiance (quantity "illuminance": E/pi); camera a name, an index or None
    (the scene's first). A setting None is the quality level's, else the tool's default
    (spp 4, gather 16, max_spp 0, pixel_error 0.02, light_samples 1, portal_samples 16 and
    sky_samples 1: a sky's directions through the scene's portals and from its own table
    per light sample).
CHOICES
    The named choices of solve() and render() ("termination", "layout", "light_choice",
    "pixel_samples", "quality"), each {name: description} as the tools' help lists them.
read_photometric(path) -> dict
    A luminaire's IES LM-63 or EULUMDAT file as the scene file's `ies =` reads it: source,
    format, type ("C", "B", "A"), symmetry, flux_lm (the interpolated table's integral),
    rated_lumens (0 for absolute photometry), lamp_set_lumens, lor (flux over rated, or
    None), peak_cd, and the table: c and gamma (degrees; for types B and A the polar angles
    about their own axis, docs/PHOTOMETRY.md), candela (len(c) x len(gamma)), tilt_angles,
    tilt_factors.
write_image(image, path, *, exposure=0, absolute=False, half=True), read_image(path)
    Through libimage: EXR/HDR linear, PNG/JPEG/TIFF display-referred, as the tools write:
    metered (exposure in EV from the meter's) unless absolute (from radiance 1 as white).
metered_exposure(image) -> float
    The meter's EV: the image's log-average luminance to middle grey, as qmcrad-render's.

Errors are Python exceptions carrying the tools' messages: SceneError (a file that cannot
be read, naming it and the line), SolutionError, ImageError, WriteError, and ValueError for
a setting the libraries refuse.
"""

from ._qmcrad import (  # noqa: F401
    __version__,
    CHOICES,
    ImageError,
    Scene,
    SceneError,
    Solution,
    SolutionError,
    WriteError,
    discrepancy,
    load_scene,
    metered_exposure,
    read_image,
    read_photometric,
    read_solution,
    replicate_seed,
    render,
    sequence,
    sequences,
    solve,
    walk_dimensions,
    write_image,
)
