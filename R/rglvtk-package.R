#' rglvtk: the RGL device system on VTK
#'
#' Interactive 3D devices for R: a scene database with undo, seven shape
#' kinds, lights, a viewpoint orbiting the data, a background with fog and a
#' bounding-box decoration, drawn by VTK 9 on screen or headless.
#' Start with [rgl.open()] and [rgl.primitives], see [rgl.scene()] for what a
#' scene holds.
#'
#' @section Numerical rules:
#' * Coordinates stay in double precision from R to the GPU (VTK shifts and
#'   scales them before they become floats), so data far from the origin --
#'   points at `1e12` with steps of `1e-3` -- render like the same data at the
#'   origin, within a pixel. Extents from `1e-15` to `1e15` render alike.
#' * A vertex with `NA`, `NaN`, `Inf` or `-Inf` drops the point, segment,
#'   triangle or quad that uses it; a surface drops the quads around a missing
#'   height before its normals are computed (only a hole); spheres and labels
#'   with a non-finite centre or radius are dropped. `rgl.scene()$shapes$dropped`
#'   counts them. `alpha` must be finite, in \[0, 1\].
#' * Degenerate faces (zero area, repeated vertices) get a fixed normal
#'   instead of NaN, so they draw nothing beside them.
#' * The view frames the bounding sphere of the data; a scene with no extent
#'   (one point, identical points) a small sphere around it, an empty scene
#'   the unit sphere. The poles `phi = +-90` are exact: the camera's up vector
#'   turns with the orbit instead of becoming parallel to the view.
#' * Bounding-box ticks: at most 100 per axis (a finer `unit` falls back to
#'   `len` ticks with a warning); `at` values outside the box, `NA` and
#'   duplicates are dropped; an axis without extent gets one tick.
#' * More than `2^31 - 1` vertices are refused before anything is copied.
#' @keywords internal
"_PACKAGE"
