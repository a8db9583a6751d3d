# Issue 22's hostile calls, each in a fresh R process with a timeout: a hang
# fails the test instead of the suite.

test_that("a FIFO, a directory or a symlink to a FIFO as a texture is an error at the call", {
  dir <- tempfile("textures")
  dir.create(dir)
  fifo <- file.path(dir, "fifo.png")
  expect_identical(system2("mkfifo", shQuote(fifo)), 0L)
  file.symlink(fifo, file.path(dir, "to-fifo.png"))
  dir.create(file.path(dir, "dir.png"))
  file.copy(system.file("textures", "particle.png", package = "rglvtk"), file.path(dir, "real.png"))
  file.symlink(file.path(dir, "real.png"), file.path(dir, "to-real.png"))
  res <- run_r(c(
    sprintf("dir <- '%s'", dir),
    "open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)",
    "before <- list(material3d(), ids3d(), par3d('bbox'))",
    "calls <- list(",
    "  material3d = function(t) material3d(texture = t),",
    "  rgl.material = function(t) rgl.material(texture = t),",
    "  bg3d = function(t) bg3d(texture = t, sphere = TRUE),",
    "  persp3d = function(t) persp3d(volcano, texture = t),",
    "  spheres3d = function(t) spheres3d(0, 0, 0, texture = t),",
    "  rgl.sprites = function(t) rgl.sprites(0, 0, 0, texture = t))",
    "for (f in c('fifo.png', 'to-fifo.png', 'dir.png')) for (name in names(calls)) {",
    "  r <- tryCatch({ calls[[name]](file.path(dir, f)); 'accepted' }, error = conditionMessage)",
    "  cat('result', name, f, ':', r, '\\n') }",
    "cat('unchanged', identical(before, list(material3d(), ids3d(), par3d('bbox'))), '\\n')",
    "material3d(texture = file.path(dir, 'to-real.png')); spheres3d(0, 0, 0)",
    "cat('symlink texture', basename(material3d('texture')), nrow(ids3d()), '\\n')"
  ), timeout = 60)
  expect_identical(res$status, 0L, info = res$output)
  lines <- grep("^result", strsplit(res$output, "\n")[[1]], value = TRUE)
  expect_length(lines, 18L)
  for (l in grep("dir.png", lines, value = TRUE, invert = TRUE)) {
    expect_match(l, "'texture' must name a regular file \\(a PNG\\), but \"[^\"]*fifo.png\" is a FIFO")
  }
  for (l in grep("dir.png", lines, value = TRUE)) {
    expect_match(l, "'texture' must name a regular file \\(a PNG\\), but \"[^\"]*dir.png\" is a directory")
  }
  expect_match(res$output, "unchanged TRUE")
  # A symlink to a PNG is followed: its sphere is drawn.
  expect_match(res$output, "symlink texture to-real.png 1")
})

test_that("invalid UTF-8 in any text entry point is an error naming that function's argument", {
  res <- run_r(c(
    "bad <- 'a\\xff\\xfe'; Encoding(bad) <- 'UTF-8'",
    "open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE); plot3d(1:3, 1:3, 1:3)",
    "before <- ids3d()",
    "calls <- list(",
    "  texts = quote(text3d(0, 0, 0, bad)), texts = quote(texts3d(0, 0, 0, texts = bad)),",
    "  text = quote(rgl.texts(0, 0, 0, bad)), text = quote(mtext3d(bad, 'x')),",
    "  main = quote(title3d(main = bad)), sub = quote(title3d(sub = bad)),",
    "  xlab = quote(title3d(xlab = bad)), ylab = quote(title3d(ylab = bad)),",
    "  zlab = quote(title3d(zlab = bad)), labels = quote(axis3d('x', at = 1:2, labels = c('a', bad))),",
    "  xlab = quote(bbox3d(xat = 1:2, xlab = c('a', bad))), ylab = quote(bbox3d(yat = 1:2, ylab = c('a', bad))),",
    "  zlab = quote(rgl.bbox(zat = 1:2, zlab = c('a', bad))), xlab = quote(rgl.bbox(xat = 1:2, xlab = c('a', bad))),",
    "  legend = quote(legend3d('topright', legend = c('a', bad))), legend = quote(legend3d('topright', c('a', bad))),",
    "  title = quote(legend3d('topright', legend = 'a', title = bad)),",
    "  main = quote(decorate3d(main = bad)), xlab = quote(plot3d(1, 1, 1, xlab = bad)),",
    "  zlab = quote(persp3d(volcano, zlab = bad)))",
    "for (i in seq_along(calls)) {",
    "  r <- tryCatch({ eval(calls[[i]]); 'accepted' }, error = conditionMessage)",
    "  cat('result', names(calls)[i], '|', r, '\\n') }",
    "cat('unchanged', identical(before$id, ids3d()$id), '\\n')"
  ), timeout = 60)
  expect_identical(res$status, 0L, info = res$output)
  lines <- grep("^result", strsplit(res$output, "\n")[[1]], value = TRUE)
  expect_length(lines, 20L)
  for (l in lines) {
    arg <- sub("^result (\\w+) \\|.*", "\\1", l)
    expect_match(l, sprintf("\\| '%s' holds invalid UTF-8 \\(label [12]\\)", arg))
  }
  # plot3d() and persp3d() check their labels before they draw (or clear).
  expect_match(res$output, "unchanged TRUE")
})

test_that("camera values the GL cannot draw with are refused by name, and the picture stays", {
  res <- run_r(c(
    "open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE); bg3d('white')",
    "spheres3d(0, 0, 0, radius = 1, color = 'red', lit = FALSE)",
    "red <- function() { f <- tempfile(fileext = '.png'); snapshot3d(f); i <- png::readPNG(f)",
    "  mean(i[, , 1] > 0.8 & i[, , 2] < 0.3) }",
    "base <- red(); view <- par3d(c('scale', 'zoom', 'FOV', 'userMatrix', 'userProjection', 'observer'))",
    "cat('base', base, '\\n')",
    "m1 <- diag(4); m1[1, 1] <- 1e308; m2 <- diag(4); m2[1, 4] <- 1e308",
    "m3 <- diag(4); m3[4, 4] <- 1e-308; m4 <- diag(4); m4[1, 1] <- 0",
    "calls <- list(",
    "  scale = quote(par3d(scale = c(1e308, 1, 1))), scale = quote(par3d(scale = c(1e-308, 1, 1))),",
    "  x = quote(aspect3d(1e308, 1, 1)), x = quote(aspect3d(1e-308, 1, 1)),",
    "  zoom = quote(par3d(zoom = 1e-308)), x = quote(observer3d(1e308, 0, 0)),",
    "  x = quote(observer3d(0, 0, 1e308)), userMatrix = quote(par3d(userMatrix = m1)),",
    "  userMatrix = quote(par3d(userMatrix = m2)), userMatrix = quote(par3d(userMatrix = m3)),",
    "  userMatrix = quote(par3d(userMatrix = m4)),",
    "  zoom = quote(view3d(zoom = 1e-300)), zoom = quote(par3d(zoom = 1e-8)),",
    "  userProjection = quote(par3d(userProjection = diag(c(1e308, 1, 1, 1)))))",
    "for (i in seq_along(calls)) {",
    "  r <- tryCatch({ eval(calls[[i]]); 'accepted' }, error = conditionMessage)",
    "  same <- identical(view, par3d(names(view))) && red() == base",
    "  cat('result', names(calls)[i], '|', r, '| unchanged', same, '\\n') }",
    "# Extreme but drawable: a view inside the sphere is all red; FOV 180 is",
    "# rgl's 179 with a warning.",
    "par3d(zoom = 1e-4); cat('zoomed in', red(), '\\n'); par3d(zoom = 1)",
    "# A tiny field of view is legal (SPEC 4: any fov in [0, 179]): the",
    "# orthographic limit, the same framing as FOV 0.",
    "par3d(FOV = 0); ortho <- red()",
    "for (v in c(1e-300, 1e-10, 1e-6)) { par3d(FOV = v); cat('tiny FOV', v, par3d('FOV') == v, red() == ortho, '\\n') }",
    "rgl.viewpoint(fov = 1e-10); cat('tiny fov', red() == ortho, '\\n'); par3d(FOV = 30)",
    "suppressWarnings(par3d(FOV = 180)); cat('FOV', par3d('FOV'), all(is.finite(par3d('projMatrix'))), '\\n')"
  ), timeout = 120)
  expect_identical(res$status, 0L, info = res$output)
  base <- as.numeric(sub(".*base ([0-9.]+).*", "\\1", res$output))
  expect_gt(base, 0.1)
  lines <- grep("^result", strsplit(res$output, "\n")[[1]], value = TRUE)
  expect_length(lines, 14L)
  for (l in lines) {
    arg <- sub("^result (\\w+) \\|.*", "\\1", l)
    expect_match(l, sprintf("\\| '%s'[^|]*(not finite|GL|singular|precision)[^|]*\\| unchanged TRUE", arg))
  }
  expect_match(res$output, "zoomed in 1 ")
  for (v in c("1e-300", "1e-10", "1e-06")) expect_match(res$output, paste("tiny FOV", v, "TRUE TRUE"))
  expect_match(res$output, "tiny fov TRUE")
  expect_match(res$output, "FOV 179 TRUE")
})

test_that("1e6 spheres at one spot draw in seconds, as one sphere does", {
  res <- run_r(c(
    "open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)",
    "snap <- function() { f <- tempfile(fileext = '.png'); snapshot3d(f); png::readPNG(f) }",
    "spheres3d(0, 0, 0, radius = 1, color = 'red'); one <- snap(); clear3d()",
    "n <- 1e6; t0 <- Sys.time()",
    "spheres3d(rep(0, n), rep(0, n), rep(0, n), radius = 1, color = 'red'); many <- snap()",
    "cat('seconds', as.numeric(Sys.time() - t0, units = 'secs'), '\\n')",
    "cat('same picture', identical(one, many), '\\n')",
    "cat('vertices', sprintf('%d', as.integer(rgl.scene()$shapes$vertices)), '\\n')",
    "# The last sphere drawn at one depth wins (VTK's depth test is 'less or",
    "# equal'); it still does when copies are left out.",
    "clear3d(); spheres3d(rep(0, 3), 0, 0, radius = 1, color = c('red', 'blue', 'red'), lit = FALSE)",
    "p <- snap(); cat('last colour', round(p[32, 32, 1:3], 2), '\\n')",
    "clear3d(); spheres3d(rep(0, 4), 0, 0, radius = 1, color = c('red', 'blue', 'red', 'blue'), lit = FALSE)",
    "p <- snap(); cat('last colour', round(p[32, 32, 1:3], 2), '\\n')"
  ), timeout = 120)
  expect_identical(res$status, 0L, info = res$output)
  # It took 178 s before copies were dropped from the drawing.
  expect_lt(as.numeric(sub(".*seconds ([0-9.e-]+).*", "\\1", res$output)), 20)
  expect_match(res$output, "same picture TRUE")
  expect_match(res$output, "vertices 1000000")  # the shape keeps every sphere
  expect_match(res$output, "last colour 1 0 0 \nlast colour 0 0 1")
})
