# rgl.pixels, rgl.projection, rgl.user2window / rgl.window2user,
# rgl.postscript and rgl.bringtotop.

# A 64 x 48 window, orthographic, twice magnified: a red quad fills the
# left half exactly (x < 0 up to the edges), a green one the bottom right
# quarter. The two black points only set the data's extent; they lie outside
# the window.
quad_scene <- function(env = parent.frame()) {
  local_device(64, 48, env = env)
  rgl.bg(color = "black")
  rgl.viewpoint(theta = 0, phi = 0, fov = 0, zoom = 0.5)
  rgl.points(c(-1, 1), c(-1, 1), c(0, 0), color = "black", lit = FALSE)
  rgl.quads(c(-1, 0, 0, -1), c(-1, -1, 1, 1), rep(0, 4), color = "red", lit = FALSE)
  rgl.quads(c(0, 1, 1, 0), c(-1, -1, 0, 0), rep(0, 4), color = "green", lit = FALSE)
}

test_that("rgl.pixels reads exact colours, alpha and depth of a known scene", {
  close_all()
  quad_scene()
  p <- rgl.pixels(c("red", "green", "blue", "alpha", "depth"))
  expect_identical(dim(p), c(64L, 48L, 5L))
  expect_identical(dimnames(p)[[3]], c("red", "green", "blue", "alpha", "depth"))
  # The left half (x = 1..32 from the left edge) is red, exactly.
  expect_true(all(p[1:32, , "red"] == 1))
  expect_true(all(p[33:64, , "red"] == 0))
  expect_true(all(p[1:32, , "green"] == 0))
  expect_true(all(p[, , "blue"] == 0))
  expect_true(all(p[, , "alpha"] == 1))
  # Depth: the z = 0 plane is half way between near and far plane; 1 where
  # nothing was drawn (the top right quarter).
  expect_equal(range(p[1:32, , "depth"]), c(0.5, 0.5), tolerance = 1e-6)
  expect_true(all(p[33:64, 25:48, "depth"] == 1))
  expect_true(all(p[33:64, 1:24, "depth"] < 1))
  # Luminance: the sum of the colours, at most 1.
  expect_identical(rgl.pixels("lum", viewport = c(0, 0, 64, 48)),
                   pmin(p[, , "red"] + p[, , "green"] + p[, , "blue"], 1))
})

test_that("rgl.pixels has RGL's orientation: [x, y] from the bottom-left corner", {
  close_all()
  quad_scene()
  green <- rgl.pixels("green")
  expect_identical(dim(green), c(64L, 48L))
  expect_true(all(green[33:64, 1:24] == 1))  # bottom right quarter
  expect_true(all(green[, 25:48] == 0))      # top half
  expect_true(all(green[1:32, ] == 0))       # left half
  # The same frame as the snapshot, whose rows run from the top.
  img <- snapshot_pixels("pixels-orientation")
  rgb <- rgl.pixels()
  for (k in 1:3) {
    expect_identical(rgb[, , k], t(img[48:1, , k]) / 255, ignore_attr = TRUE)
  }
})

test_that("rgl.pixels reads a block, drops length-1 dimensions and reads the current frame", {
  close_all()
  quad_scene()
  block <- rgl.pixels(c("red", "depth"), viewport = c(30, 10, 4, 3))
  expect_identical(dim(block), c(4L, 3L, 2L))
  expect_identical(block[, 1, "red"], c(1, 1, 0, 0))  # columns 31..34
  expect_identical(rgl.pixels("red", viewport = c(0, 0, 1, 1)), c(red = 1))
  expect_length(rgl.pixels("red", viewport = c(5, 5, 3, 1)), 3)
  expect_identical(dim(rgl.pixels("red", viewport = c(0, 0, 0, 0))), c(0L, 0L))
  # A change shows in the next read without an explicit render.
  rgl.bg(color = "blue")
  expect_true(all(rgl.pixels("blue", viewport = c(40, 30, 10, 10)) == 1))
  rgl.pop()
  expect_true(all(rgl.pixels("green")[33:64, 1:24] == 0))
})

test_that("rgl.pixels refuses bad arguments and reads nothing", {
  close_all()
  quad_scene()
  expect_error(rgl.pixels(viewport = c(60, 0, 10, 10)),
               "'viewport' c\\(60, 0, 10, 10\\) reaches outside the 64 x 48 window")
  expect_error(rgl.pixels(viewport = c(0, 0, 64, 49)), "'viewport'.*outside")
  expect_error(rgl.pixels(viewport = c(0, 0, 10)), "'viewport' must be 4 whole numbers")
  expect_error(rgl.pixels(viewport = c(-1, 0, 10, 10)), "'viewport' must have x, y")
  expect_error(rgl.pixels(viewport = c(0, 0, 1.5, 2)), "'viewport' must be 4 whole")
  expect_error(rgl.pixels("purple"), "'component' must be one or more of .* not \"purple\"")
  expect_error(rgl.pixels(character()), "'component'")
  expect_error(rgl.pixels(top = NA), "'top' must be TRUE or FALSE")
})

test_that("every classic device function opens a device when none is open", {
  close_all()
  withr::defer(close_all())
  expect_identical(dim(rgl.pixels("red")), c(512L, 512L))
  expect_true(rgl.cur() > 0)
  close_all()
  expect_length(rgl.projection()$view, 4)
  expect_true(rgl.cur() > 0)
  close_all()
  expect_null(rgl.bringtotop())
  expect_true(rgl.cur() > 0)
  close_all()
  f <- tempfile(fileext = ".eps")
  rgl.postscript(f)
  expect_true(rgl.cur() > 0 && file.exists(f))
})

test_that("rgl.projection gives the camera VTK draws with", {
  close_all()
  local_device(160, 100)
  rgl.points(c(-1, 2, 0.5), c(0, 1, 3), c(-0.5, 0.5, 2))
  for (vp in list(list(30, 20, 60, 0), list(-100, 70, 30, 0.3), list(45, -10, 0, 0.5), list(0, 15, 60, 3))) {
    rgl.viewpoint(vp[[1]], vp[[2]], fov = vp[[3]], zoom = vp[[4]])
    p <- rgl.projection()
    v <- rglvtk:::rglvtk_test_vtk_camera()
    expect_equal(p$model, v$model, tolerance = 1e-12)
    expect_equal(p$proj, v$proj, tolerance = 1e-12)
    expect_identical(p$view, c(x = 0L, y = 0L, width = 160L, height = 100L))
  }
})

# Window coordinates of five points as classic rgl 1.0.1 computes them for the
# same camera (tools/rgl-reference-projection.R).
rgl_points <- cbind(c(-1, 2, 0.3, 1.7, -0.2), c(0, 1, 0.25, 0.9, 0.6), c(-0.5, 0.5, 0.1, -0.4, 0.3))
rgl_reference <- list(
  list(w = 256, h = 192, theta = 30, phi = 20, fov = 60,
       u2w = c(0.351853589, 0.834999112, 0.457543814, 0.773635322, 0.354127646, 0.487717117,
               0.527774929, 0.441581991, 0.58512817, 0.532102448, 0.959163941, 0.277023439,
               0.771545131, 0.654359418, 0.761259588),
       w2u = c(0.791872996, 0.889575881, 1.33238971, 0.707301238, 0.783588011, 2.08309828,
               1.78210838, 0.674765207, -3.06379861)),
  list(w = 160, h = 200, theta = -50, phi = 40, fov = 45,
       u2w = c(0.0955422674, 0.850024118, 0.48550818, 0.612752727, 0.428386257, 0.280229227,
               0.690193108, 0.4260675, 0.706153434, 0.3979738, 0.604625493, 0.766387245,
               0.689819068, 0.835641883, 0.504166182),
       w2u = c(-1.10206145, 0.127596363, 3.58263567, 1.1415353, 0.907918542, 1.35913966,
               0.621061768, 0.312483769, -0.666557204)),
  list(w = 240, h = 180, theta = 120, phi = 10, fov = 0,
       u2w = c(0.767518798, 0.232481202, 0.503029617, 0.44265483, 0.520395527, 0.40645902,
               0.593540976, 0.437453646, 0.55389002, 0.569286283, 0.837669985, 0.162329937,
               0.57936562, 0.111091657, 0.719308532),
       w2u = c(2.56684663, 0.499999888, -1.74886787, 0.13471537, 0.499999985, 1.52429143,
               0.0832750352, 6.46544643e-08, -0.233498941)))

test_that("rgl.user2window and rgl.window2user agree with classic rgl", {
  close_all()
  for (r in rgl_reference) {
    local_device(r$w, r$h)
    rgl.viewpoint(r$theta, r$phi, fov = r$fov)
    rgl.points(rgl_points)
    u <- rgl.user2window(rgl_points)
    expect_identical(dim(u), c(5L, 3L))
    # rgl computes in single precision.
    expect_lt(max(abs(u - matrix(r$u2w, 5))), 1e-6)
    w <- rgl.window2user(c(0.25, 0.5, 0.8), c(0.3, 0.5, 0.9), c(0, 0.5, 0.99))
    expect_lt(max(abs(w - matrix(r$w2u, 3))), 1e-5)
    rgl.close()
  }
})

test_that("window2user inverts user2window, and the forms of x, y, z work", {
  close_all()
  local_device(120, 90)
  rgl.points(rgl_points)
  rgl.viewpoint(70, -35, fov = 40, zoom = 0.2)
  w <- rgl.user2window(rgl_points)
  expect_equal(rgl.window2user(w), rgl_points, tolerance = 1e-10, ignore_attr = TRUE)
  expect_equal(rgl.user2window(list(x = rgl_points[, 1], y = rgl_points[, 2],
                                    z = rgl_points[, 3])), w)
  expect_equal(rgl.user2window(rgl_points[, 1], rgl_points[, 2], rgl_points[, 3]), w)
  # The centre of the data is in the middle of the window.
  expect_equal(rgl.user2window(0.5, 0.5, 0)[1:2], c(0.5, 0.5), tolerance = 1e-12)
  # A projection passed in is used as it is, and checked.
  p <- rgl.projection()
  expect_equal(rgl.user2window(rgl_points, projection = p), w)
  expect_error(rgl.user2window(1, 2, 3, projection = list(model = diag(3))), "'projection'")
  expect_error(rgl.window2user(0.5, 0.5, projection = "x"), "'projection'")
  expect_error(rgl.user2window(NULL), "'x'")
  expect_error(rgl.user2window("a", "b", "c"), "'x' must be numeric")
  expect_identical(dim(rgl.user2window(numeric(), numeric(), numeric())), c(0L, 3L))
})

test_that("a point shows in the snapshot where user2window puts it, at its depth", {
  close_all()
  local_device(160, 120)
  rgl.points(rgl_points, color = "black", lit = FALSE)
  rgl.viewpoint(25, 30, fov = 50)
  at <- c(1.2, 0.8, 0.25)
  rgl.points(at[1], at[2], at[3], color = "red", size = 7, lit = FALSE)
  img <- snapshot_pixels("user2window")
  w <- rgl.user2window(at[1], at[2], at[3])
  seen <- centre_of(img, c(255, 0, 0))
  # Columns count from the left, rows of the PNG from the top.
  # Within the half pixel a point snaps to.
  expect_lt(abs(seen[["x"]] - (w[1] * 160 + 0.5)), 0.75)
  expect_lt(abs(seen[["y"]] - ((1 - w[2]) * 120 + 0.5)), 0.75)
  depth <- rgl.pixels("depth")[round(w[1] * 160 + 0.5), round(w[2] * 120 + 0.5)]
  expect_equal(depth, w[3], tolerance = 1e-4)
  # And back: the pixel's window coordinates with its depth give the point.
  expect_equal(drop(rgl.window2user(w)), at, tolerance = 1e-9)
})

# --- rgl.postscript ----------------------------------------------------------

postscript_scene <- function(env = parent.frame()) {
  local_device(200, 150, env = env)
  rgl.bg(color = "black")
  rgl.quads(c(-1, 0, 0, -1), c(-1, -1, 1, 1), rep(0, 4), color = "red", lit = FALSE)
  rgl.spheres(0.5, 0.4, 0.2, radius = 0.4, color = "yellow")
  rgl.lines(c(-1, 1), c(-0.8, -0.8), c(0.3, 0.3), color = "cyan", size = 3, lit = FALSE)
  rgl.texts(0, 1.1, 0, "Hello", color = "green")
}

# Pixels that are not (nearly) black, as a logical matrix [row, column].
foreground <- function(img) img[, , 1] + img[, , 2] + img[, , 3] > 60

test_that("rgl.postscript writes valid files of every format", {
  close_all()
  postscript_scene()
  heads <- c(eps = "^%!PS-Adobe-3.0 EPSF", ps = "^%!PS-Adobe-3.0", pdf = "^%PDF-1",
             svg = "^<\\?xml", tex = "^% Title")
  for (fmt in names(heads)) {
    f <- tempfile(fileext = paste0(".", fmt))
    expect_invisible(out <- rgl.postscript(f, fmt = fmt))
    expect_identical(out, f)
    expect_true(file.exists(f), info = fmt)
    expect_match(readLines(f, n = 1, warn = FALSE), heads[[fmt]], info = fmt)
    expect_gt(file.size(f), 100)
  }
  f <- tempfile(fileext = ".svg")
  rgl.postscript(f, fmt = "svg")
  svg <- paste(readLines(f, warn = FALSE), collapse = "\n")
  expect_match(svg, "<polygon")
  expect_match(svg, "<text[^>]*>Hello</text>")
  expect_match(svg, "</svg>\\s*$")
  # The TeX picture includes the graphics by the file's own name.
  tex <- tempfile(fileext = ".tex")
  rgl.postscript(tex, fmt = "tex")
  expect_match(paste(readLines(tex), collapse = "\n"),
               paste0("\\\\includegraphics\\[scale=1\\]\\{", sub("\\.tex$", "", tex), "\\}"))
  expect_match(paste(readLines(tex), collapse = "\n"), "\\{Hello\\}")
})

test_that("drawText = FALSE leaves the text out", {
  close_all()
  postscript_scene()
  f <- tempfile(fileext = ".svg")
  rgl.postscript(f, fmt = "svg", drawText = FALSE)
  svg <- paste(readLines(f, warn = FALSE), collapse = "\n")
  expect_no_match(svg, "<text")
  expect_match(svg, "<polygon")
  g <- tempfile(fileext = ".eps")
  rgl.postscript(g, drawText = FALSE)
  expect_false(any(grepl("(Hello)", readLines(g, warn = FALSE), fixed = TRUE)))
  rgl.postscript(g, drawText = TRUE)
  expect_true(any(grepl("(Hello)", readLines(g, warn = FALSE), fixed = TRUE)))
})

test_that("the rasterised PDF and EPS show the shapes of the snapshot", {
  skip_if_not(nzchar(Sys.which("pdftoppm")), "pdftoppm (poppler-utils) is not installed")
  close_all()
  postscript_scene()
  rgl.pop()  # the label: rasterisers draw other fonts
  snap <- snapshot_pixels("postscript-snapshot")
  pdf <- tempfile(fileext = ".pdf")
  rgl.postscript(pdf, fmt = "pdf")
  img <- rasterise_pdf(pdf)
  expect_identical(dim(img)[1:2], c(150L, 200L))
  # The same shapes, up to the edges of the pixels.
  a <- foreground(snap)
  b <- foreground(img)
  expect_gt(sum(a & b) / sum(a | b), 0.95)
  # The red quad stays red, the sphere yellowish.
  expect_gt(share_of_colour(img, c(255, 0, 0), tol = 10), 0.9 * share_of_colour(snap, c(255, 0, 0), tol = 10))
  skip_if_not(nzchar(Sys.which("gs")), "ghostscript is not installed")
  eps <- tempfile(fileext = ".eps")
  rgl.postscript(eps, fmt = "eps")
  out <- tempfile(fileext = ".png")
  system2("gs", c("-q", "-dSAFER", "-dBATCH", "-dNOPAUSE", "-sDEVICE=png16m", "-r72",
                  "-dEPSCrop", paste0("-sOutputFile=", out), shQuote(eps)))
  e <- png::readPNG(out) * 255
  expect_identical(dim(e)[1:2], c(150L, 200L))
  b <- foreground(e)
  expect_gt(sum(a & b) / sum(a | b), 0.95)
})

test_that("rgl.postscript exports spheres as meshes and leaves quality and picture as they were", {
  close_all()
  postscript_scene()
  before <- snapshot_pixels("postscript-before")
  quality <- rgl.quality()
  scene <- rgl.scene()
  expect_identical(scene$pipeline$sphere.imposters, 1)
  f <- tempfile(fileext = ".svg")
  rgl.postscript(f, fmt = "svg")
  expect_identical(rgl.quality(), quality)
  after <- rgl.scene()
  expect_identical(after$shapes, scene$shapes)
  expect_identical(after$pipeline, scene$pipeline)
  expect_identical(snapshot_pixels("postscript-after"), before, ignore_attr = TRUE)
  # The sphere is there as many faces, not one square.
  polygons <- sum(grepl("<polygon", readLines(f, warn = FALSE)))
  expect_gt(polygons, 200)
})

test_that("rgl.postscript writes atomically and refuses bad arguments", {
  close_all()
  postscript_scene()
  f <- tempfile(fileext = ".eps")
  writeLines("old", f)
  rgl.postscript(f)
  expect_match(readLines(f, n = 1), "^%!PS-Adobe")
  dir <- dirname(f)
  expect_length(list.files(dir, pattern = paste0("^\\.", basename(f)), all.files = TRUE), 0)
  missing_dir <- file.path(tempfile(), "x.eps")
  expect_error(rgl.postscript(missing_dir), "cannot write the vector graphics.*No such file")
  expect_false(file.exists(missing_dir))
  expect_error(rgl.postscript("/proc/rglvtk.eps"), "cannot write the vector graphics")
  expect_error(rgl.postscript(tempdir()), "is a directory")
  expect_error(rgl.postscript(f, fmt = "png"), "'fmt' must be one of")
  expect_error(rgl.postscript(f, fmt = "pgf"), "'fmt' \"pgf\" is not offered by VTK")
  expect_error(rgl.postscript(NA_character_), "'filename'")
  expect_error(rgl.postscript(c("a", "b")), "'filename'")
  expect_error(rgl.postscript(f, drawText = "yes"), "'drawText' must be TRUE or FALSE")
})

test_that("rgl.postscript on a full disk is an error naming the file, and the old file stays", {
  # A file-size limit makes writes past 64 KiB fail (EFBIG) like a full disk;
  # GL2PS itself reports nothing, so only the file's missing end shows it.
  dir <- tempfile()
  dir.create(dir)
  on.exit(unlink(dir, recursive = TRUE))
  out <- run_r_with_file_limit(c(
    "library(rglvtk); options(rglvtk.display = 'private')",
    # A surface: faces that do not cross, so GL2PS's BSP sort stays small.
    "rgl.open(300, 300, offscreen = TRUE)",
    "rgl.surface(1:40, 1:40, outer(1:40, 1:40, function(a, b) sin(a / 5) * cos(b / 5)), color = 'red')",
    sprintf("dir <- '%s'", dir),
    "for (fmt in c('eps', 'pdf', 'svg')) {",
    "  f <- file.path(dir, paste0('v.', fmt)); writeLines('old content', f)",
    "  r <- tryCatch({ rgl.postscript(f, fmt = fmt); 'written' }, error = conditionMessage)",
    "  cat(fmt, '|', r, '| old', identical(readLines(f, warn = FALSE), 'old content'), '\\n')",
    "}",
    "cat('entries', sort(list.files(dir, all.files = TRUE, no.. = TRUE)), '\\n')"
  ))
  for (fmt in c("eps", "pdf", "svg")) {
    expect_match(out, sprintf("%s \\| cannot write the vector graphics to '[^']*v\\.%s'.*cut short.*\\| old TRUE",
                              fmt, fmt), info = out)
  }
  expect_match(out, "entries v\\.eps v\\.pdf v\\.svg *$")
})

# --- rgl.bringtotop ------------------------------------------------------------

test_that("rgl.bringtotop does nothing offscreen and checks its argument", {
  close_all()
  local_device(32, 32)
  expect_invisible(out <- rgl.bringtotop())
  expect_null(out)
  expect_warning(rgl.bringtotop(stay = TRUE), "'stay' is not implemented")
  expect_error(rgl.bringtotop(stay = NA), "'stay' must be TRUE or FALSE")
  expect_error(rgl.bringtotop(stay = 1), "'stay'")
})

test_that("rgl.bringtotop raises a shown window above the others", {
  skip_if_not(nzchar(Sys.which("xwininfo")), "xwininfo (x11-utils) is not installed")
  user <- local_user_display()
  res <- run_r(c(
    "a <- rgl.open(60, 60, offscreen = FALSE); wa <- rglvtk:::rglvtk_device_info()$window",
    "b <- rgl.open(60, 60, offscreen = FALSE); wb <- rglvtk:::rglvtk_device_info()$window",
    # xwininfo lists the root's children from the top of the stack down.
    "top <- function() {",
    "  l <- system('xwininfo -root -children', intern = TRUE)",
    "  ids <- strtoi(regmatches(l, regexpr('0x[0-9a-f]+', l)), 16L)",
    "  ids <- ids[ids %in% c(wa, wb)]",
    "  if (ids[1] == wa) 'a' else 'b'",
    "}",
    "cat('first', top(), '\\n')",
    "rgl.set(a); rgl.bringtotop(); cat('raised', top(), '\\n')",
    "rgl.set(b); rgl.pixels('red', viewport = c(0, 0, 2, 2)); cat('pixels', top(), '\\n')",
    "rgl.set(a); rgl.pixels('red', viewport = c(0, 0, 2, 2), top = FALSE); cat('untouched', top(), '\\n')"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "first b")
  expect_match(res$output, "raised a")
  expect_match(res$output, "pixels b")
  expect_match(res$output, "untouched b")
})
