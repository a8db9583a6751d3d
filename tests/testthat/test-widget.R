# The web viewer (R/widget.R, inst/htmlwidgets): structure without a
# browser; pictures in headless Chromium (skipped with a message when it is
# not installed: tools/install.sh installs it), compared with the device's
# snapshot of the same scene. Every browser run has a time limit.

chromium <- function() {
  p <- Sys.which(c("chromium", "chromium-browser", "google-chrome"))
  p <- p[nzchar(p)]
  if (!length(p)) skip("Chromium is not installed (tools/install.sh installs Debian's chromium)")
  p[[1]]
}

# A screenshot of `html` at size x size pixels, taken by headless Chromium
# with a new profile and no network; each try at most 90 seconds.
browser_shot <- function(html, size = 400) {
  exe <- chromium()
  png <- tempfile(fileext = ".png")
  # A second try (in a profile of its own: a killed browser leaves its lock)
  # when the browser wrote nothing: on a machine loaded many times over,
  # headless Chromium has hung past the limit once in a suite run (a shot
  # takes 4-6 s otherwise).
  for (attempt in 1:2) {
    profile <- tempfile("chromium-profile-")
    dir.create(profile)
    args <- c("--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
              "--disable-background-networking", "--disable-component-update", "--disable-sync",
              "--no-first-run", paste0("--user-data-dir=", profile),
              sprintf("--window-size=%d,%d", size, size), "--hide-scrollbars",
              "--virtual-time-budget=5000", paste0("--screenshot=", png),
              paste0("file://", normalizePath(html)))
    status <- suppressWarnings(system2("timeout", c("90", shQuote(exe), shQuote(args)),
                                       stdout = FALSE, stderr = FALSE, timeout = 120))
    unlink(profile, recursive = TRUE)
    if (file.exists(png)) break
  }
  if (!file.exists(png)) fail(sprintf("Chromium wrote no screenshot (status %s)", status))
  img <- png::readPNG(png)[, , 1:3]
  img
}

# Pixels that are not the white background.
foreground <- function(img) apply(abs(img - 1), c(1, 2), max) > 0.1

# Centre (row, column) of the pixels close to `rgb` (0..1).
centre_of <- function(img, rgb, tol = 0.25) {
  hit <- abs(img[, , 1] - rgb[1]) < tol & abs(img[, , 2] - rgb[2]) < tol &
    abs(img[, , 3] - rgb[3]) < tol
  w <- which(hit, arr.ind = TRUE)
  c(row = mean(w[, 1]), col = mean(w[, 2]), n = nrow(w))
}

two_spheres <- function(env = parent.frame()) {
  open3d(windowRect = c(0, 0, 400, 400), offscreen = TRUE)
  withr::defer(close3d(), envir = env)
  spheres3d(0, 0, 0, radius = 1, color = "red")
  spheres3d(2, 0, 0, radius = 0.5, color = "blue")
  segments3d(c(-1, 3), c(-1.2, -1.2), c(0, 0), color = "black", lwd = 2)
  triangles3d(c(1, 2.5, 1), c(-1, -1, -1), c(0.8, 0.8, 1.8), color = "green", alpha = 0.5)
}

# The device's own picture of the scene the widget shows: RGB in [0, 1], as
# browser_shot() gives the browser's.
device_picture <- function() snapshot_pixels("widget-device")[, , 1:3] / 255

save_widget <- function(w) {
  f <- tempfile(fileext = ".html")
  htmlwidgets::saveWidget(w, f, selfcontained = TRUE)
  f
}

test_that("rglvtkWidget() embeds the scene's glb and the device's size", {
  two_spheres()
  w <- rglvtkWidget()
  expect_s3_class(w, c("rglvtkWidget", "htmlwidget"))
  expect_length(w$x$subscenes, 1)
  expect_equal(w$x$subscenes[[1]]$viewport, c(0L, 0L, 400L, 400L))
  glb <- jsonlite::base64_dec(w$x$subscenes[[1]]$glb)
  expect_equal(rawToChar(glb[1:4]), "glTF")
  f <- tempfile(fileext = ".glb")
  writeGLTF(f)
  expect_equal(glb, readBin(f, "raw", file.size(f)))
  expect_equal(c(w$sizingPolicy$defaultWidth, w$sizingPolicy$defaultHeight), c(400, 400))
  expect_equal(rglvtkWidget(width = 300, height = 200)$width, 300L)
  expect_s3_class(rglwidget(), "rglvtkWidget")
  expect_error(rglwidget(x = list()), "'x'")
  expect_error(rglvtkWidget(width = 0), "'width'")
  expect_error(rglvtkWidget(ids = "a"), "'ids'")
})

test_that("a 4096^2 texture goes into the widget and the glTF as a compressed PNG", {
  # In a subprocess: the peak RSS (VmHWM, reset through clear_refs) of
  # rglwidget() alone. It added 3 GB and an 89 MB string when the pixels
  # went in stored raw and were base64-encoded in R.
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "rss <- function(k) as.numeric(sub('[^0-9]*([0-9]+).*', '\\\\1',",
    "  grep(paste0('^', k, ':'), readLines('/proc/self/status'), value = TRUE))) * 1024",
    "reset_peak <- function() cat('5', file = sprintf('/proc/%d/clear_refs', Sys.getpid()))",
    "n <- 4096; img <- array(0, c(n, n, 3))",
    "img[, , 1] <- rep(seq(0, 1, length.out = n), each = n); img[1:(n / 2), , 3] <- 1",
    "tex <- tempfile(fileext = '.png'); png::writePNG(img, tex); rm(img)",
    "open3d(windowRect = c(0, 0, 200, 200), offscreen = TRUE)",
    "quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 0, texcoords = cbind(c(0, 1, 1, 0), c(0, 0, 1, 1)),",
    "        texture = tex, color = 'white')",
    "rglvtk:::rglvtk_render_now(); invisible(gc()); before <- rss('VmRSS'); reset_peak()",
    "w <- rglwidget()",
    "peak <- rss('VmHWM')",
    "glb <- jsonlite::base64_dec(w$x$subscenes[[1]]$glb)",
    "f <- tempfile(fileext = '.glb'); writeGLTF(f)",
    "stopifnot(identical(glb, readBin(f, 'raw', file.size(f))))",
    "at <- grepRaw(as.raw(c(0x89, 0x50, 0x4e, 0x47)), glb)",
    "back <- png::readPNG(glb[at:length(glb)])",
    "cat(sprintf('png %d growth %.0f string %d dim %s corner %.3f %.3f\\n', file.size(tex),",
    "  (peak - before) / 1e6, nchar(w$x$subscenes[[1]]$glb), paste(dim(back), collapse = 'x'),",
    "  back[1, n, 1], back[n, 1, 3]))"), timeout = 240)
  expect_identical(res$status, 0L, info = res$output)
  m <- as.numeric(regmatches(res$output, regexec(
    "png (\\d+) growth (-?\\d+) string (\\d+)", res$output))[[1]][-1])
  expect_length(m, 3)
  # The texture's pixels come back (the top row's right end red, the
  # bottom row's left end without blue).
  expect_match(res$output, "dim 4096x4096x4 corner 1.000 0.000", fixed = TRUE)
  # The string is the base64 of a .glb near the PNG's own size, not of
  # 67 MB of pixels ...
  expect_lt(m[3], 4 / 3 * 4 * m[1] + 1e5)
  # ... and the call's memory is a few times that, not 40 bytes a byte.
  expect_lt(m[2], 50)
})

test_that("a self-contained saved widget needs nothing from the network", {
  two_spheres()
  f <- save_widget(rglvtkWidget())
  html <- paste(readLines(f, warn = FALSE), collapse = "\n")
  expect_false(grepl("<script[^>]+src=\"https?:", html))
  expect_true(grepl("three.js", html, fixed = TRUE) || grepl("THREE", html, fixed = TRUE))
  expect_true(grepl("rglvtkWidget", html, fixed = TRUE))
})

test_that("in Chromium the widget shows what rgl.snapshot() shows", {
  chromium()
  two_spheres()
  a <- device_picture()
  b <- browser_shot(save_widget(rglvtkWidget()))
  expect_equal(dim(b), c(400, 400, 3))
  fa <- foreground(a)
  fb <- foreground(b)
  overlap <- sum(fa & fb) / sum(fa | fb)
  expect_gt(overlap, 0.9)
  # The spheres in their colours at the same places (within 3 pixels).
  for (rgb in list(c(0.8, 0, 0), c(0, 0, 0.8))) {
    ca <- centre_of(a, rgb)
    cb <- centre_of(b, rgb)
    expect_gt(cb[["n"]], 0.5 * ca[["n"]])
    expect_lt(max(abs(ca[1:2] - cb[1:2])), 3)
  }
  # The translucent green triangle blends with the white background.
  g <- centre_of(b, c(0.5, 1, 0.5), tol = 0.2)
  expect_gt(g[["n"]], 200)
})

test_that("a mouse drag in Chromium turns the view", {
  chromium()
  two_spheres()
  f <- save_widget(rglvtkWidget())
  before <- browser_shot(f)
  # A drag from the centre to the left, dispatched once the widget is drawn.
  drag <- paste0(
    "<script>(function wait() {",
    "var el = document.querySelector('.rglvtkWidget');",
    "if (!el || el.getAttribute('data-rglvtk-ready') !== 'true') return setTimeout(wait, 50);",
    "var c = el.querySelector('canvas');",
    "var r = c.getBoundingClientRect(), x = r.left + r.width / 2, y = r.top + r.height / 2;",
    "c.dispatchEvent(new MouseEvent('mousedown', {clientX: x, clientY: y, button: 0, bubbles: true}));",
    "for (var i = 1; i <= 10; i++) window.dispatchEvent(new MouseEvent('mousemove',",
    " {clientX: x - 12 * i, clientY: y, button: 0, bubbles: true}));",
    "window.dispatchEvent(new MouseEvent('mouseup', {bubbles: true}));",
    "})();</script></body>")
  html <- readLines(f, warn = FALSE)
  writeLines(sub("</body>", drag, html, fixed = TRUE), f)
  after <- browser_shot(f)
  # Turned about the screen's vertical axis: the red sphere moves across.
  r0 <- centre_of(before, c(0.8, 0, 0))
  r1 <- centre_of(after, c(0.8, 0, 0))
  expect_gt(abs(r1[["col"]] - r0[["col"]]), 15)
  expect_gt(mean(foreground(before) != foreground(after)), 0.02)
})

test_that("the widget draws the bbox, labels, points and lines of the scene", {
  chromium()
  open3d(windowRect = c(0, 0, 400, 400), offscreen = TRUE)
  on.exit(close3d())
  points3d(c(0, 1), c(0, 1), c(0, 1), color = "red", size = 8)
  segments3d(c(0, 1), c(1, 0), c(0, 0), color = "blue", lwd = 3)
  text3d(0.5, 0.5, 1, "label", color = "purple")
  rgl.bbox(color = c("#333377", "black"))
  b <- browser_shot(save_widget(rglvtkWidget()))
  expect_gt(centre_of(b, c(0.2, 0.2, 0.47), tol = 0.06)[["n"]], 5000)  # the box's far faces
  expect_gt(centre_of(b, c(0.63, 0.13, 0.94), tol = 0.2)[["n"]], 20)   # the purple label
  expect_gt(centre_of(b, c(1, 0, 0), tol = 0.1)[["n"]], 60)            # two 8-pixel points
  # WebGL draws lines 1 pixel wide whatever lwd (as in rgl's rglwidget()).
  expect_gt(centre_of(b, c(0, 0, 1), tol = 0.4)[["n"]], 60)            # the line
})

# A document of three drawing chunks, one that draws nothing and one that
# turns the hook off.
three_chunk_rmd <- function() {
  rmd <- tempfile(fileext = ".Rmd")
  writeLines(c(
    "---", "title: three scenes", "---",
    "```{r, include = FALSE}", "library(rglvtk)", "setupKnitr(autoprint = TRUE)", "```",
    "```{r one}", "spheres3d(0, 0, 0, radius = 1, color = 'red')", "```",
    "```{r two}", "points3d(1:3, 1:3, 1:3, color = 'blue', size = 5)", "```",
    "```{r three}", "surface3d(1:3, 1:3, matrix(c(1, 2, 1, 2, 3, 2, 1, 2, 1), 3), color = 'orange')",
    "```",
    "```{r none}", "1 + 1", "```",
    "```{r off, rglvtk = FALSE}", "spheres3d(0, 0, 0)", "close3d()", "```"), rmd)
  rmd
}

test_that("setupKnitr(): three drawing chunks give three live viewers in HTML", {
  skip_if_not(rmarkdown::pandoc_available(), "pandoc is not installed")
  rmd <- three_chunk_rmd()
  html <- rmarkdown::render(rmd, "html_document", output_dir = tempfile(), quiet = TRUE,
                            envir = new.env())
  page <- paste(readLines(html, warn = FALSE), collapse = "\n")
  expect_equal(lengths(regmatches(page, gregexpr("class=\"rglvtkWidget html-widget", page))), 3)
  expect_false(grepl("<img", page, fixed = TRUE))
  expect_length(rgl.dev.list(), 0)  # rgl.closewindows closed every chunk's device
})

test_that("setupKnitr(): the same chunks give three PNGs in Word, LaTeX and Markdown", {
  skip_if_not(rmarkdown::pandoc_available(), "pandoc is not installed")
  rmd <- three_chunk_rmd()
  docx <- rmarkdown::render(rmd, "word_document", output_dir = tempfile(), quiet = TRUE,
                            envir = new.env())
  media <- grep("^word/media/.*\\.png$", utils::unzip(docx, list = TRUE)$Name, value = TRUE)
  expect_length(media, 3)
  tex <- rmarkdown::render(rmd, rmarkdown::latex_document(), output_dir = tempfile(),
                           quiet = TRUE, envir = new.env())
  expect_equal(sum(grepl("\\\\includegraphics.*(one|two|three)-1", readLines(tex))), 3)
  md <- tempfile(fileext = ".md")
  withr::with_dir(dirname(md), knitr::knit(rmd, output = md, quiet = TRUE, envir = new.env()))
  figs <- regmatches(readLines(md), regexpr("[^(]*one-1\\.png", readLines(md)))
  expect_length(figs, 1)
  # The first chunk's picture is the device's snapshot: a red sphere.
  img <- png::readPNG(file.path(dirname(md), figs))
  red <- img[, , 1] > 0.5 & img[, , 2] < 0.3 & img[, , 3] < 0.3
  expect_gt(mean(red), 0.1)
  expect_length(rgl.dev.list(), 0)
})

test_that("setupKnitr(): the same chunks give a PDF with three pictures", {
  skip_if_not(rmarkdown::pandoc_available(), "pandoc is not installed")
  skip_if(!nzchar(Sys.which("pdflatex")),
          "LaTeX is not installed (tools/install.sh installs Debian's texlive-latex-extra)")
  rmd <- three_chunk_rmd()
  pdf <- rmarkdown::render(rmd, "pdf_document", output_dir = tempfile(), quiet = TRUE,
                           envir = new.env())
  expect_true(file.exists(pdf))
  # pdfimages (poppler-utils) lists every image of the file; a PNG with an
  # alpha channel brings an "smask" row of its own.
  rows <- system2("pdfimages", c("-list", shQuote(pdf)), stdout = TRUE)
  kinds <- vapply(strsplit(trimws(rows[-(1:2)]), " +"), `[`, "", 3)
  expect_equal(sum(kinds == "image"), 3)
  # The first picture is the red sphere of the first chunk.
  dir <- tempfile()
  dir.create(dir)
  system2("pdfimages", c("-png", shQuote(pdf), file.path(dir, "img")))
  first <- png::readPNG(sort(list.files(dir, full.names = TRUE))[[1]])
  red <- first[, , 1] > 0.5 & first[, , 2] < 0.3 & first[, , 3] < 0.3
  expect_gt(mean(red), 0.1)
  expect_length(rgl.dev.list(), 0)
})

test_that("hooks without a device, and bad setupKnitr() arguments", {
  while (rgl.cur() != 0) rgl.close()
  expect_null(hook_rgl(FALSE, list(), environment()))
  expect_null(hook_webgl(TRUE, list(), environment()))
  expect_error(setupKnitr(autoprint = NA), "'autoprint'")
  expect_error(setupKnitr(rgl.newwindow = "yes"), "'rgl.newwindow'")
})

# A 16 x 16 PNG, red with its top half yellow: which part of a texture lands where
# shows in both pictures.
two_band_texture <- function() {
  tex <- tempfile(fileext = ".png")
  img <- array(0, c(16, 16, 3))
  img[, , 1] <- 1
  img[1:8, , 2] <- 1
  png::writePNG(img, tex)
  tex
}

test_that("the issue's full scene in Chromium overlaps the device's snapshot", {
  chromium()
  open3d(windowRect = c(0, 0, 400, 400), offscreen = TRUE)
  on.exit(close3d())
  tex <- two_band_texture()
  points3d(c(0, 1), c(0, 1), c(0, 1), color = "red", size = 8)
  segments3d(c(0, 1), c(1, 0), c(0, 0), color = "blue")
  surface3d(c(0, 0.5, 1), c(0, 0.5, 1), matrix(c(0, 0.1, 0, 0.1, 0.2, 0.1, 0, 0.1, 0), 3),
            color = "orange", alpha = 0.5)
  spheres3d(0.25, 0.75, 0.5, radius = 0.15, color = "white", texture = tex)
  spheres3d(0.75, 0.25, 0.5, radius = 0.15, color = "green")
  text3d(0.5, 0.5, 1, "label", color = "purple")
  rgl.bbox(color = c("#333377", "black"))
  a <- device_picture()
  b <- browser_shot(save_widget(rglvtkWidget()))
  fa <- foreground(a)
  fb <- foreground(b)
  # Measured: 0.97 of the union in both (0.87 before the widget drew the
  # box's faces the device draws and placed and sized the labels as it
  # does, in its font); what is left is the browser's anti-aliased edges and
  # its glyphs against FreeType's hinted ones.
  expect_gt(sum(fa & fb) / sum(fa | fb), 0.90)
  expect_gt(sum(fa & fb) / sum(fa), 0.95)
  # The green sphere in the same place.
  ga <- centre_of(a, c(0, 0.8, 0))
  gb <- centre_of(b, c(0, 0.8, 0))
  expect_lt(max(abs(ga[1:2] - gb[1:2])), 3)
})

test_that("the mouse wheel in Chromium zooms the view", {
  chromium()
  two_spheres()
  f <- save_widget(rglvtkWidget())
  before <- browser_shot(f)
  wheel <- paste0(
    "<script>(function wait() {",
    "var el = document.querySelector('.rglvtkWidget');",
    "if (!el || el.getAttribute('data-rglvtk-ready') !== 'true') return setTimeout(wait, 50);",
    "el.querySelector('canvas').dispatchEvent(new WheelEvent('wheel',",
    " {deltaY: -350, bubbles: true, cancelable: true}));",
    "})();</script></body>")
  writeLines(sub("</body>", wheel, readLines(f, warn = FALSE), fixed = TRUE), f)
  after <- browser_shot(f)
  # Zoomed in by e^0.7 (about 2): the red sphere covers about four times the pixels.
  n0 <- centre_of(before, c(0.8, 0, 0))[["n"]]
  n1 <- centre_of(after, c(0.8, 0, 0))[["n"]]
  expect_gt(n1 / n0, 2.5)
  expect_lt(n1 / n0, 6)
})

# Pixels whose colour differs by more than 0.1 in some channel.
changed <- function(a, b) apply(abs(a - b), c(1, 2), max) > 0.1

# A drag of `dx` pixels from window pixel (x, y) (from the top left) in the
# saved widget `f`, dispatched once it is drawn.
add_drag <- function(f, x, y, dx) {
  drag <- sprintf(paste0(
    "<script>(function wait() {",
    "var el = document.querySelector('.rglvtkWidget');",
    "if (!el || el.getAttribute('data-rglvtk-ready') !== 'true') return setTimeout(wait, 50);",
    "var c = el.querySelector('canvas'), r = c.getBoundingClientRect();",
    "var x = r.left + %d, y = r.top + %d;",
    "c.dispatchEvent(new MouseEvent('mousedown', {clientX: x, clientY: y, button: 0, bubbles: true}));",
    "for (var i = 1; i <= 10; i++) window.dispatchEvent(new MouseEvent('mousemove',",
    " {clientX: x + %d * i / 10, clientY: y, button: 0, bubbles: true}));",
    "window.dispatchEvent(new MouseEvent('mouseup', {bubbles: true}));",
    "})();</script></body>"), x, y, dx)
  writeLines(sub("</body>", drag, readLines(f, warn = FALSE), fixed = TRUE), f)
}

test_that("in Chromium each subscene of mfrow3d() has its viewport, viewpoint and background", {
  chromium()
  open3d(windowRect = c(0, 0, 400, 400), offscreen = TRUE)
  on.exit(close3d())
  mfrow3d(1, 2)
  bg3d("yellow")
  view3d(theta = 0, phi = 0)
  triangles3d(c(0, 1, 0), c(0, 0, 1), c(0, 0, 0), color = "red")
  points3d(0.8, 0, 0.8, color = "blue", size = 10)
  next3d()
  bg3d("lightblue")
  view3d(theta = 90, phi = 60)
  triangles3d(c(0, 1, 0), c(0, 0, 1), c(0, 0, 0), color = "red")
  points3d(0.8, 0, 0.8, color = "blue", size = 10)
  w <- rglvtkWidget()
  expect_length(w$x$subscenes, 3)  # the root and the two of mfrow3d()
  expect_equal(w$x$subscenes[[2]]$viewport, c(0L, 0L, 200L, 400L))
  expect_equal(w$x$subscenes[[3]]$viewport, c(200L, 0L, 200L, 400L))
  a <- device_picture()
  f <- save_widget(w)
  b <- browser_shot(f)
  # Each half in its background colour, as the device draws them.
  yellow <- c(1, 1, 0)
  lightblue <- unname(grDevices::col2rgb("lightblue")[, 1] / 255)
  expect_equal(b[10, 10, ], yellow, tolerance = 0.02)
  expect_equal(b[390, 390, ], lightblue, tolerance = 0.02)
  expect_lt(mean(changed(a, b)), 0.03)
  # The blue point where the device draws it in each half, and in
  # different places in the two halves (their own viewpoints).
  left <- 1:200
  right <- 201:400
  pa <- list(centre_of(a[, left, ], c(0, 0, 1), 0.2), centre_of(a[, right, ], c(0, 0, 1), 0.2))
  pb <- list(centre_of(b[, left, ], c(0, 0, 1), 0.2), centre_of(b[, right, ], c(0, 0, 1), 0.2))
  for (k in 1:2) {
    expect_gt(pb[[k]][["n"]], 50)
    expect_lt(max(abs(pa[[k]][1:2] - pb[[k]][1:2])), 3)
  }
  expect_gt(max(abs(pb[[1]][1:2] - pb[[2]][1:2])), 10)
  # A drag in the right half turns the right half's view only.
  add_drag(f, 300, 200, -100)
  d <- browser_shot(f)
  expect_lt(mean(changed(b[, left, ], d[, left, ])), 0.001)
  expect_gt(mean(changed(b[, right, ], d[, right, ])), 0.01)
})

test_that("in Chromium fog fades the far shapes as on the device", {
  chromium()
  for (type in c("linear", "exp", "exp2")) {
    open3d(windowRect = c(0, 0, 400, 400), offscreen = TRUE)
    for (i in 0:4) spheres3d(i, 0, -2 * i, radius = 0.5, color = "red")
    view3d(theta = 30, phi = 10)
    plain <- tempfile(fileext = ".png")
    rgl.snapshot(plain)
    bg3d(color = "white", fogtype = type)
    a <- device_picture()
    b <- browser_shot(save_widget(rglvtkWidget()))
    close3d()
    # Measured: 0.4 % of the pixels differ (spheres' rims), against 3 %
    # between the device's pictures with and without fog.
    near <- mean(changed(a, b))
    far <- mean(changed(png::readPNG(plain)[, , 1:3], b))
    expect_lt(near, 0.01)
    expect_gt(far, 3 * near)
  }
})

test_that("in Chromium the background sphere is drawn as on the device", {
  chromium()
  open3d(windowRect = c(0, 0, 400, 400), offscreen = TRUE)
  on.exit(close3d())
  tex <- two_band_texture()
  bg3d(color = c("white", "white"), sphere = TRUE, back = "filled", texture = tex)
  spheres3d(0, 0, 0, radius = 0.3, color = "red")
  view3d(theta = 40, phi = 20)
  a <- device_picture()
  b <- browser_shot(save_widget(rglvtkWidget()))
  expect_lt(mean(changed(a, b)), 0.04)
  # The texture's yellow half and red half, around the red ball.
  expect_gt(centre_of(b, c(1, 1, 0), 0.1)[["n"]], 5000)
  expect_gt(centre_of(b[, 1:60, ], c(1, 0, 0), 0.1)[["n"]], 5000)
  expect_gt(mean(foreground(b)), 0.95)
})

test_that("in Chromium bbox3d() has its faces, ticks and labels where the device puts them", {
  chromium()
  open3d(windowRect = c(0, 0, 400, 400), offscreen = TRUE)
  on.exit(close3d())
  spheres3d(c(0, 1), c(0, 1), c(0, 1), radius = 0.2, color = "red")
  text3d(0.5, 0.5, 0.5, "big", cex = 2, color = "blue")
  bbox3d(color = c("#333377", "black"))
  a <- device_picture()
  b <- browser_shot(save_widget(rglvtkWidget()))
  fa <- foreground(a)
  fb <- foreground(b)
  # Measured 0.97 (0.83 with rgl.bbox()'s edges: rgl 1.x puts the x labels
  # on top and the z labels on the right here).
  expect_gt(sum(fa & fb) / sum(fa | fb), 0.92)
  # The z tick labels right of the box, as the device draws them (the
  # glyphs themselves differ: the browser's rasteriser against FreeType's).
  za <- which(fa[, 295:340], arr.ind = TRUE)
  zb <- which(fb[, 295:340], arr.ind = TRUE)
  expect_gt(nrow(zb), 0.6 * nrow(za))
  expect_lt(nrow(zb), 1.6 * nrow(za))
  expect_lt(max(abs(range(za[, 1]) - range(zb[, 1]))), 3)
  expect_lt(max(abs(range(za[, 2]) - range(zb[, 2]))), 4)
})

test_that("in Chromium floating margin text follows the bbox3d() ticks' edge as on the device", {
  chromium()
  open3d(windowRect = c(0, 0, 400, 400), offscreen = TRUE)
  on.exit(close3d())
  spheres3d(c(0, 1), c(0, 1), c(0, 1), radius = 0.1, color = "grey50")
  bbox3d(color = c("#DDDDDD", "black"))
  mtext3d("XXXX", edge = "x", line = 3, floating = TRUE, color = "red", cex = 1.5)
  mtext3d("ZZZZ", edge = "z", line = 3, floating = TRUE, color = "blue", cex = 1.5)
  before <- device_picture()
  # Turned half round: the ticks, and the labels with them, change edges on
  # the device; the widget is made in this view.
  view3d(theta = 160, phi = 25)
  a <- device_picture()
  b <- browser_shot(save_widget(rglvtkWidget()))
  red <- c(1, 0, 0)
  blue <- c(0, 0, 1)
  moved <- centre_of(a, red)[c("row", "col")] - centre_of(before, red)[c("row", "col")]
  expect_gt(max(abs(moved)), 40)
  for (rgb in list(red, blue)) {
    ca <- centre_of(a, rgb)
    cb <- centre_of(b, rgb)
    expect_gt(cb[["n"]], 0.5 * ca[["n"]])
    expect_lt(max(abs(cb[c("row", "col")] - ca[c("row", "col")])), 8)
  }
})

test_that("in Chromium point lights light the scene as on the device", {
  chromium()
  open3d(windowRect = c(0, 0, 400, 400), offscreen = TRUE)
  on.exit(close3d())
  x <- seq(-1, 1, length.out = 41)
  surface3d(x, x, matrix(0, 41, 41), color = "white", specular = "black")
  clear3d("lights")
  light3d(x = 0.5, y = 0.4, z = 0.3, viewpoint.rel = FALSE, diffuse = "gold")
  light3d(x = -2, y = 0, z = 0, diffuse = "grey30")  # from the viewer's left
  view3d(theta = 0, phi = -40)
  a <- device_picture()
  b <- browser_shot(save_widget(rglvtkWidget()))
  fa <- foreground(a)
  fb <- foreground(b)
  expect_gt(sum(fa & fb) / sum(fa | fb), 0.9)
  both <- fa & fb
  # The gradient: as bright under the lamp, as dark away from it.
  expect_gt(diff(range(b[, , 1][both])), 0.5)
  expect_lt(mean(abs(a[, , 1][both] - b[, , 1][both])), 0.02)
  expect_lt(mean(abs(a[, , 3][both] - b[, , 3][both])), 0.02)
  # The brightest spot in the same place (within 4 pixels).
  spot <- function(img) {
    w <- which(both & img[, , 2] >= quantile(img[, , 2][both], 0.99), arr.ind = TRUE)
    colMeans(w)
  }
  expect_lt(max(abs(spot(a) - spot(b))), 4)
})

test_that("no font file's path goes into a saved widget or a .gltf", {
  # A font copied under tempdir() (options(rglvtk.font)) and the system's
  # DejaVu files: the saved files used to carry each one's absolute path.
  sys_font <- "/usr/share/fonts/truetype/dejavu/DejaVuSerif-Bold.ttf"
  skip_if_not(file.exists(sys_font), "DejaVu fonts are not installed")
  open3d(windowRect = c(0, 0, 200, 200), offscreen = TRUE)
  withr::defer(close3d())
  text3d(0, 0, 0, "serif bold", family = "serif", font = 2)
  own <- file.path(tempdir(), "own-font.ttf")
  file.copy("/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf", own, overwrite = TRUE)
  withr::with_options(list(rglvtk.font = own), text3d(1, 1, 1, "mono"))
  bbox3d()
  f <- save_widget(rglvtkWidget())
  html <- paste(readLines(f, warn = FALSE), collapse = "\n")
  glbs <- regmatches(html, gregexpr('"glb":"[A-Za-z0-9+/=]+"', html))[[1]]
  expect_length(glbs, 1)
  glb <- jsonlite::base64_dec(sub('^"glb":"(.*)"$', "\\1", glbs))
  json <- rawToChar(glb[20 + seq_len(readBin(glb[13:16], "integer", size = 4, endian = "little"))])
  gltf_file <- tempfile(fileext = ".gltf")
  writeGLTF(gltf_file)
  gltf <- paste(readLines(gltf_file, warn = FALSE), collapse = "\n")
  for (text in list(html, json, gltf)) {
    for (path in c("/usr/share/fonts", tempdir(), normalizePath(tempdir()), ".ttf")) {
      expect_false(grepl(path, text, fixed = TRUE), info = path)
    }
  }
  # What the viewer draws the labels with instead: the families read from
  # the files.
  expect_match(gltf, '"font":{"family":"DejaVu Serif","generic":"serif","bold":true', fixed = TRUE)
  expect_match(gltf, '"font":{"family":"DejaVu Sans Mono","generic":"monospace"', fixed = TRUE)
  expect_match(json, '"family":"DejaVu Sans Mono"', fixed = TRUE)
})
