# The rgl 1.x *3d layer under random calls with valid and invalid arguments, in a
# subprocess: R must never die, no call may take long, and every call that fails must
# leave the scene -- the objects, the subscenes, the persistent material and the
# par3d() values -- as it was. The functions are those of `fuzz3d_functions` that the
# package has, so the fuzzer grows with the *3d layer. RGLVTK_FUZZ_CALLS sets the number
# of calls (default 900).

# The selection functions run on the fuzzer's offscreen devices, where they do
# not wait for a person; play3d() and movie3d() get a short duration (their
# default play3d() runs for ever), movie3d() writes its frames into the
# fuzzer's directory.
fuzz3d_functions <- c(
  "open3d", "close3d", "set3d", "clear3d", "pop3d", "ids3d", "points3d", "lines3d",
  "segments3d", "triangles3d", "quads3d", "spheres3d", "text3d", "texts3d", "sprites3d",
  "particles3d", "surface3d", "terrain3d", "abclines3d", "planes3d", "clipplanes3d",
  "bg3d", "material3d", "light3d", "view3d", "par3d", "snapshot3d", "observer3d",
  "plot3d", "persp3d", "decorate3d", "aspect3d", "axes3d", "axis3d", "box3d", "bbox3d",
  "title3d", "mtext3d", "grid3d", "legend3d", "bgplot3d", "arrow3d", "polygon3d",
  "triangulate", "cylinder3d", "ellipse3d", "shade3d", "wire3d", "dot3d", "mesh3d",
  "tmesh3d", "qmesh3d", "as.mesh3d", "cube3d", "translate3d", "rotate3d", "scale3d",
  "transform3d", "addNormals", "mergeVertices", "subdivision3d", "shapelist3d",
  "rotationMatrix", "par3dinterp", "spin3d", "readOBJ", "readSTL", "writeOBJ",
  "writePLY", "writeSTL", "newSubscene3d", "useSubscene3d", "mfrow3d", "next3d",
  "tagged3d", "projectDown", "addToSubscene3d", "delFromSubscene3d",
  # Issues 18-20: more of the mesh functions and transforms, the readers and
  # writers, selection, animation, the widget.
  "extrude3d", "turn3d", "deform.mesh3d", "divide.mesh3d", "normalize.mesh3d",
  "icosahedron3d", "dodecahedron3d", "octahedron3d", "tetrahedron3d", "cuboctahedron3d",
  "oh3d", "asEuclidean", "asHomogeneous", "asEuclidean2", "asHomogeneous2", "scaleMatrix",
  "translationMatrix", "identityMatrix", "readPLY", "writeGLTF", "writeVTK", "select3d",
  "selectpoints3d", "identify3d", "rgl.select", "selectionFunction3d", "play3d", "movie3d",
  "rglwidget", "setUserCallbacks", "rgl.setMouseCallbacks", "rgl.setWheelCallback",
  "subsceneList", "rootSubscene", "gc3d",
  # Reading objects back.
  "rgl.attrib", "rgl.attrib.count", "rgl.attrib.info")

fuzz3d_script <- function(calls, seed, dir) {
  c(sprintf("set.seed(%d); calls <- %d; dir <- '%s'", seed, calls, dir),
    "setwd(dir)",
    "options(rglvtk.display = 'private', warn = 1)",
    sprintf("wanted <- %s", paste(deparse(fuzz3d_functions), collapse = "")),
    "have <- intersect(wanted, getNamespaceExports('rglvtk'))",
    "funs <- mget(have, envir = asNamespace('rglvtk'))",
    "funs$open3d <- function(...) open3d(..., offscreen = TRUE)",
    "funs$snapshot3d <- function(...) snapshot3d(file.path(dir, 'snap.png'), ...)",
    "if ('play3d' %in% have) funs$play3d <- function(...) play3d(..., duration = 0.2)",
    "if ('movie3d' %in% have) funs$movie3d <- function(...)",
    "  movie3d(..., duration = 0.2, dir = dir, convert = FALSE, verbose = FALSE)",
    "texture_ok <- file.path(dir, 'ok.png'); png::writePNG(array(0.5, c(4, 4, 3)), texture_ok)",
    "writeLines('not a mesh', file.path(dir, 'bad.obj'))",
    # Garbage and odd files for the readers and writers: random bytes, a
    # binary STL cut short, a PLY header promising 1e12 vertices, a FIFO that
    # nothing reads or writes, a symbolic link, a directory, a file in a
    # directory that does not exist.
    "writeBin(as.raw(sample(0:255, 3000, TRUE)), file.path(dir, 'noise.ply'))",
    "writeBin(as.raw(c(rep(0, 80), 255, 255, 0, 0, 1:60)), file.path(dir, 'cut.stl'))",
    "writeLines(c('ply', 'format ascii 1.0', 'element vertex 1000000000000', 'property float x', 'end_header'), file.path(dir, 'huge.ply'))",
    "system2('mkfifo', shQuote(file.path(dir, 'fifo.obj')))",
    # Issue 22: a FIFO as a texture, invalid UTF-8 for the text functions,
    # camera values the GL cannot draw with, many copies of one sphere.
    "system2('mkfifo', shQuote(file.path(dir, 'fifo.png')))",
    "bad_utf8 <- 'a\\xff\\xfe'; Encoding(bad_utf8) <- 'UTF-8'",
    "file.symlink(file.path(dir, 'ok.png'), file.path(dir, 'link.gltf'))",
    "cube <- if ('cube3d' %in% have) cube3d() else NULL",
    "vals <- list(NULL, NA, NaN, Inf, -Inf, 1e308, 0, -1, 0.5, 1:3, numeric(0), 'a',",
    "  c('a', NA), list(1, 2), matrix(1:6, 2), matrix(rnorm(12), 4), diag(4), TRUE,",
    "  c(TRUE, NA), '\\u03b1\\u00e9', factor('a'), 1e6, rnorm(7), rnorm(12), 'red',",
    "  c('red', 'blue'), '#12345', texture_ok, file.path(dir, 'bad.obj'), '/no/such/file',",
    "  'x', 'y+-', 'lines', 'shapes', 'lights', 'bbox', 'all', 99L, 1L, 2L,",
    "  function(x, y) x + y, y ~ x, cube, volcano[1:5, 1:6], data.frame(a = 1:3, b = 3:1),",
    "  'lequal', 'always', c('src_alpha', 'one'), 'one', 4L, 6L, -1e5,",
    "  file.path(dir, 'noise.ply'), file.path(dir, 'cut.stl'), file.path(dir, 'huge.ply'),",
    "  file.path(dir, 'fifo.obj'), file.path(dir, 'link.gltf'), dir, file.path(dir, 'out.vtm'),",
    "  file.path(dir, 'no', 'such', 'dir.ply'), function(time) list(zoom = 1 + time),",
    "  function(...) stop('callback error'), 0:2,",
    "  file.path(dir, 'fifo.png'), bad_utf8, c('ok', bad_utf8), 1e-308, 1e-10, 179.99,",
    "  c(1e308, 1, 1), c(1e-308, 1, 1), diag(c(1e308, 1, 1, 1)), rep(0, 1e4))",
    "mat <- c('color', 'alpha', 'size', 'lwd', 'front', 'back', 'lit', 'texture', 'add',",
    "  'type', 'radius', 'xlim', 'aspect', 'col', 'tag', 'tags', 'margin', 'floating',",
    "  'shapes', 'userMatrix', 'pos', 'adj',",
    "  'fixedSize', 'rotating', 'spriteOrigin', 'depth_test', 'depth_mask', 'blend',",
    "  'polygon_offset', 'main', 'sub', 'xlab', 'labels', 'legend', 'title', 'texts', 'text',",
    "  'zoom', 'scale', 'FOV', 'fov', 'userProjection', 'x')",
    "scene <- function() if (rgl.cur() > 0) list(rgl.scene(), ids3d('all', subscene = 0),",
    "  currentSubscene3d(), material3d(), par3d(no.readonly = TRUE)) else NULL",
    "failures <- 0; unchanged <- 0; changed_on_error <- character(); slow <- character()",
    "for (i in seq_len(calls)) {",
    "  f <- sample(names(funs), 1)",
    "  args <- sample(vals, sample(0:4, 1), replace = TRUE)",
    "  if (runif(1) < 0.4) args[sample(mat, 1)] <- sample(vals, 1)",
    "  before <- scene()",
    "  started <- Sys.time()",
    "  r <- tryCatch({",
    "    setTimeLimit(elapsed = 30, transient = TRUE)",
    "    suppressWarnings(utils::capture.output(out <- do.call(funs[[f]], args)))",
    "  }, error = function(e) e)",
    "  setTimeLimit(elapsed = Inf)",
    "  took <- as.numeric(Sys.time() - started, units = 'secs')",
    "  if (took > 20) slow <- c(slow, sprintf('%s (%.0f s)', f, took))",
    "  if (inherits(r, 'error') && !f %in% c('open3d', 'close3d', 'set3d')) {",
    "    failures <- failures + 1",
    "    if (identical(before, scene())) unchanged <- unchanged + 1 else",
    "      changed_on_error <- c(changed_on_error, paste(f, conditionMessage(r)))",
    "  }",
    "  if (rgl.cur() == 0 && runif(1) < 0.5) open3d(offscreen = TRUE, windowRect = c(0, 0, 64, 64))",
    "  if (i %% 50 == 0 && rgl.cur() > 0) rgl.snapshot(file.path(dir, 'check.png'))",
    "}",
    "cat('functions', length(funs), 'calls', calls, 'failures', failures, 'unchanged', unchanged, '\\n')",
    "if (length(changed_on_error)) cat('CHANGED:', head(changed_on_error, 5), sep = '\\n')",
    "if (length(slow)) cat('SLOW:', slow, sep = '\\n')",
    "cat('alive\\n')")
}

test_that("random *3d calls never kill R or hang, and failed calls leave the scene unchanged", {
  calls <- as.integer(Sys.getenv("RGLVTK_FUZZ_CALLS", "900"))
  dir <- tempfile("fuzz3d")
  dir.create(dir)
  withr::defer(unlink(dir, recursive = TRUE))
  res <- run_r(fuzz3d_script(calls, 20261217, dir), env = "DISPLAY=", timeout = 900)
  expect_fuzz_survived(res)
})
