# Random API calls with valid and invalid arguments, in a subprocess: R must
# never die, and every call that fails must leave the scene as it was.
# RGLVTK_FUZZ_CALLS sets the number of calls (default 1200).

fuzz_script <- function(calls, seed, dir) {
  c(sprintf("set.seed(%d); calls <- %d; dir <- '%s'", seed, calls, dir),
    # Relative names the fuzzer passes as file names resolve inside `dir`.
    "setwd(dir)",
    "options(rglvtk.display = 'private', warn = 1)",
    "texture_ok <- file.path(dir, 'ok.png'); png::writePNG(array(0.5, c(4, 4, 3)), texture_ok)",
    "texture_bad <- file.path(dir, 'bad.png'); writeLines('not a png', texture_bad)",
    "texture_cut <- file.path(dir, 'cut.png'); b <- readBin(texture_ok, 'raw', 1e4)",
    "writeBin(b[1:20], texture_cut)",
    # Issue 22: a FIFO as a texture, labels that are not UTF-8.
    "texture_fifo <- file.path(dir, 'fifo.png'); system2('mkfifo', shQuote(texture_fifo))",
    "bad_utf8 <- 'a\\xff\\xfe'; Encoding(bad_utf8) <- 'UTF-8'",
    "vals <- list(NULL, NA, NaN, Inf, -Inf, 1e308, -1e308, 0, -1, 0.5, 1:3, numeric(0),",
    "  character(0), 'a', c('a', NA), list(1, 2), matrix(1:6, 2), TRUE, c(TRUE, NA),",
    "  strrep('x', 1e5), '\\u03b1\\u00e9\\u4e2d', factor('a'), 1e9, complex(real = 1),",
    "  rnorm(7), rnorm(12), 'red', c('red', 'blue'), '#12345', texture_ok, texture_bad,",
    "  texture_cut, '/no/such/file.png', '/proc/x.png', file.path(dir, 'snap.png'),",
    "  'lines', 'fill', 'cull', 'shapes', 'lights', 'bbox', 99L, 1L, 2L, texture_fifo,",
    "  bad_utf8, c('ok', bad_utf8))",
    "mat <- c('color', 'alpha', 'size', 'front', 'back', 'lit', 'texture', 'smooth', 'fog',",
    "  'xlab', 'zlab')",
    "funs <- list(",
    "  rgl.points = rgl.points, rgl.lines = rgl.lines, rgl.triangles = rgl.triangles,",
    "  rgl.quads = rgl.quads, rgl.spheres = rgl.spheres, rgl.surface = rgl.surface,",
    "  rgl.texts = function(...) rgl.texts(..., text = sample(vals, 1)[[1]]),",
    "  rgl.viewpoint = rgl.viewpoint, rgl.light = rgl.light, rgl.bg = rgl.bg,",
    "  rgl.bbox = rgl.bbox, rgl.pop = rgl.pop, rgl.clear = rgl.clear, rgl.set = rgl.set,",
    "  rgl.snapshot = rgl.snapshot, rgl.quality = rgl.quality,",
  "  rgl.sprites = rgl.sprites, rgl.abclines = rgl.abclines, rgl.planes = rgl.planes,",
  "  rgl.clipplanes = rgl.clipplanes, rgl.pixels = rgl.pixels, rgl.postscript = rgl.postscript,",
  "  rgl.projection = rgl.projection, rgl.user2window = rgl.user2window,",
  "  rgl.window2user = rgl.window2user, rgl.bringtotop = rgl.bringtotop,",
    "  newSubscene3d = newSubscene3d, useSubscene3d = useSubscene3d, subsceneInfo = subsceneInfo,",
    "  mfrow3d = mfrow3d, layout3d = layout3d, next3d = next3d, ids3d = ids3d, pop3d = pop3d,",
    "  addToSubscene3d = addToSubscene3d, delFromSubscene3d = delFromSubscene3d, gc3d = gc3d,",
    "  rgl.open = function(...) rgl.open(..., offscreen = TRUE), rgl.close = function(...) rgl.close())",
    "scene <- function() if (rgl.cur() > 0) list(rgl.scene(), ids3d('all', subscene = 0),",
    "  currentSubscene3d()) else NULL",
    "failures <- 0; unchanged <- 0; changed_on_error <- character()",
    "for (i in seq_len(calls)) {",
    "  f <- sample(names(funs), 1)",
    "  args <- sample(vals, sample(0:4, 1), replace = TRUE)",
    "  if (runif(1) < 0.4) args[[sample(mat, 1)]] <- sample(vals, 1)[[1]]",
    "  before <- scene()",
    "  r <- tryCatch(suppressWarnings(do.call(funs[[f]], args)), error = function(e) e)",
    "  if (inherits(r, 'error') && !f %in% c('rgl.open', 'rgl.close', 'rgl.set')) {",
    "    failures <- failures + 1",
    "    if (identical(before, scene())) unchanged <- unchanged + 1 else",
    "      changed_on_error <- c(changed_on_error, paste(f, conditionMessage(r)))",
    "  }",
    "  if (rgl.cur() == 0 && runif(1) < 0.5) rgl.open(64, 64, offscreen = TRUE)",
    "  if (i %% 50 == 0 && rgl.cur() > 0) rgl.snapshot(file.path(dir, 'check.png'))",
    "}",
    "cat('calls', calls, 'failures', failures, 'unchanged', unchanged, '\\n')",
    "if (length(changed_on_error)) cat('CHANGED:', head(changed_on_error, 5), sep = '\\n')",
    "cat('alive\\n')")
}

test_that("1000+ random calls never kill R and failed calls leave the scene unchanged", {
  calls <- as.integer(Sys.getenv("RGLVTK_FUZZ_CALLS", "1200"))
  # Everything the fuzzer writes (files it names, "#12345", "lights", ...)
  # lands in a directory of the session's tempdir(), gone when the test ends.
  dir <- tempfile("fuzz")
  dir.create(dir)
  withr::defer(unlink(dir, recursive = TRUE))
  res <- run_r(fuzz_script(calls, 20261213, dir), env = "DISPLAY=", timeout = 600)
  expect_fuzz_survived(res)
})

