# Sizes and values at the edge (issue 22, items 5 and 6): supersampling past
# the GL's largest frame, requests the memory cannot hold, shared textures, tick
# counts, coordinates whose extent overflows. Heavy cases run in fresh
# processes, some under an address-space limit (ulimit -v), each with a timeout.

# What the process uses, in MB: "VmRSS" now, "VmHWM" at its peak.
status_mb_code <- c(
  "status_mb <- function(key) {",
  "  s <- grep(paste0('^', key, ':'), readLines('/proc/self/status'), value = TRUE)",
  "  as.numeric(gsub('[^0-9]', '', s)) / 1024",
  "}")

test_that("supersampling beyond the GL's largest frame renders in tiles, without a warning", {
  # 5462 x 3 = 16386 pixels: wider than the GL renders (16384 under
  # llvmpipe), which used to reduce the factor; tiles of 1024 do not care.
  # 64 rows keep the frame cheap (the 5461^2 case: test-snapshot-memory.R).
  res <- run_r_limited(c(
    "w <- 'none'",
    "withCallingHandlers({",
    "  rgl.open(width = 5462, height = 64, quality = 'best', offscreen = TRUE)",
    "  rgl.spheres(c(-1, 1), c(0, 0), c(0, 0), radius = 0.5, color = 'orange')",
    "  f <- tempfile(fileext = '.png')",
    "  rgl.snapshot(f)",
    "}, warning = function(e) { w <<- conditionMessage(e); invokeRestart('muffleWarning') })",
    "cat('WARNING:', w, '\\n')",
    "cat('TILES:', rgl.scene()$pipeline$snapshot.tiles, '\\n')",
    "img <- png::readPNG(f)",
    "cat('SIZE:', dim(img)[1:2], '\\n')",
    "cat('ORANGE:', mean(img[, , 1] > 0.9 & img[, , 3] < 0.1), '\\n')",
    # Averaged 3 x 3 blocks: the spheres' edges take in-between colours.
    "edge <- img[, , 1] > 0.2 & img[, , 1] < 0.8 & img[, , 3] < 0.1",
    "cat('EDGE:', sum(edge), '\\n')"), timeout = 120)
  expect_equal(res$status, 0, info = res$output)
  expect_match(res$output, "WARNING: none")
  expect_match(res$output, "SIZE: 64 5462")
  tiles <- as.numeric(sub(".*TILES: ([0-9]+).*", "\\1", res$output))
  expect_gt(tiles, 16)
  orange <- as.numeric(sub(".*ORANGE: ([0-9.e-]+).*", "\\1", res$output))
  expect_gt(orange, 1e-4)
  edge <- as.numeric(sub(".*EDGE: ([0-9]+).*", "\\1", res$output))
  expect_gt(edge, 0)
})

test_that("a request the memory cannot hold is a clear error that says how much it needs", {
  res <- run_r_limited(c(
    "rgl.open(width = 64, height = 64, offscreen = TRUE)",
    "n <- 5e7",
    "x <- numeric(n)",
    "r <- tryCatch(rgl.points(x, x, x), error = function(e) conditionMessage(e))",
    "cat('POINTS:', r, '\\n')",
    "y <- matrix(0, 6000, 6000)",
    "r <- tryCatch(rgl.surface(1:6000, 1:6000, y), error = function(e) conditionMessage(e))",
    "cat('SURFACE:', r, '\\n')",
    "rm(x, y); invisible(gc())",
    "r <- tryCatch(rgl.spheres(z <- numeric(4e7), z, z, radius = 1), error = function(e) conditionMessage(e))",
    "cat('SPHERES:', r, '\\n')",
    "cat('SHAPES:', nrow(rgl.scene()$shapes), '\\n')",
    "rgl.triangles(c(-1, 1, 0), c(-1, -1, 1), c(0, 0, 0), color = 'red', lit = FALSE)",
    "f <- tempfile(fileext = '.png')",
    "rgl.snapshot(f)",
    "cat('RED:', mean(png::readPNG(f)[, , 1] > 0.9), '\\n')"),
    limit_kb = 4e6, timeout = 120)
  expect_equal(res$status, 0, info = res$output)
  expect_match(res$output, paste0("POINTS: 5e7 points \\('x', 'y', 'z'\\) need about 8.0 GB of ",
                                  "memory, but only [0-9.]+ [MG]B are available"))
  expect_match(res$output, paste0("SURFACE: a 6000 x 6000 surface's 3.6e7 nodes \\('y'\\) need ",
                                  "about 6.8 GB of memory"))
  expect_match(res$output, "SPHERES: 4e7 spheres \\('x', 'y', 'z'\\) need about 11 GB")
  expect_no_match(res$output, "bad_alloc")
  expect_match(res$output, "SHAPES: 0")  # the refused shapes changed nothing
  red <- as.numeric(sub(".*RED: ([0-9.e-]+).*", "\\1", res$output))
  expect_gt(red, 0.05)
})

# A PNG file of a small image whose header declares `width` x `height`.
write_declared_png <- function(file, width, height) {
  png::writePNG(array(0.5, c(4, 4, 3)), file)
  bytes <- readBin(file, "raw", file.info(file)$size)
  be32 <- function(v) as.raw(c(v %/% 2^24, (v %/% 2^16) %% 256, (v %/% 2^8) %% 256, v %% 256))
  bytes[17:20] <- be32(width)
  bytes[21:24] <- be32(height)
  # CRC-32 of the IHDR chunk's type and data, in doubles (bitwXor() takes
  # 32-bit signed integers: xor the 16-bit halves).
  xor32 <- function(a, b) {
    bitwXor(a %/% 65536, b %/% 65536) * 65536 + bitwXor(a %% 65536, b %% 65536)
  }
  crc <- 0xFFFFFFFF
  for (b in as.integer(bytes[13:29])) {
    crc <- xor32(crc, b)
    for (k in 1:8) crc <- if (crc %% 2 == 1) xor32(crc %/% 2, 0xEDB88320) else crc %/% 2
  }
  bytes[30:33] <- be32(xor32(crc, 0xFFFFFFFF))
  writeBin(bytes, file)
  file
}

test_that("a texture's declared size is checked against the memory before it is decoded", {
  png_file <- write_declared_png(tempfile(fileext = ".png"), 16384, 16384)
  res <- run_r_limited(c(
    "rgl.open(width = 64, height = 64, offscreen = TRUE)",
    sprintf("r <- tryCatch(rgl.surface(1:3, 1:3, matrix(0, 3, 3), texture = '%s'),", png_file),
    "  error = function(e) conditionMessage(e))",
    "cat('TEXTURE:', r, '\\n')"), limit_kb = 3e6, timeout = 60)
  expect_equal(res$status, 0, info = res$output)
  expect_match(res$output, "TEXTURE: the texture '.*' \\(16384 x 16384 pixels\\) and its copies need about 3.8 GB of memory")
})

test_that("shapes textured from one file share one decoded image and one GL texture", {
  tex <- tempfile(fileext = ".png")
  set.seed(1)
  png::writePNG(array(runif(2048 * 2048 * 3), c(2048, 2048, 3)), tex)
  res <- run_r_limited(c(status_mb_code,
    "rgl.open(width = 128, height = 128, offscreen = TRUE)",
    "f <- tempfile(fileext = '.png')",
    "rgl.snapshot(f)",
    "add <- function(i) rgl.surface(1:3 + 3 * i, 1:3, matrix(0, 3, 3), lit = FALSE,",
    sprintf("  texture = '%s')", tex),
    "add(0); rgl.snapshot(f); gc(); one <- status_mb('VmRSS')",
    "for (i in 1:8) add(i)",
    "rgl.snapshot(f); gc(); nine <- status_mb('VmRSS')",
    "cat('GROWTH-MB:', nine - one, '\\n')"), timeout = 120)
  expect_equal(res$status, 0, info = res$output)
  # One image is 16 MB decoded and as much again in the GL (and its
  # conversion for textype "rgb"): 8 more unshared would add about 400 MB.
  growth <- as.numeric(sub(".*GROWTH-MB: ([0-9.e-]+).*", "\\1", res$output))
  expect_lt(growth, 40)
})

test_that("a bbox's 'at' ticks are capped at 1000 per axis, with an error naming the argument", {
  local_device()
  rgl.points(c(0, 1), c(0, 1), c(0, 1))
  expect_error(rgl.bbox(xat = seq(0, 1, length.out = 1e5)),
               "'xat' must have at most 1000 tick values, not 100000")
  expect_error(rgl.bbox(zat = seq(0, 1, length.out = 1001)), "'zat' must have at most 1000")
  expect_silent(rgl.bbox(yat = seq(0, 1, length.out = 1000)))
})

test_that("vertices beyond +-1e35 are dropped with a warning and the other shapes still render", {
  local_device()
  expect_warning(rgl.points(c(0, 1e308, -1e308), c(0, 0, 1e308), c(0, 0, 0), size = 5),
                 "2 vertices beyond \\+-1e35 in 'x', 'y', 'z' dropped")
  expect_warning(rgl.spheres(0, 0, 0, radius = 1e300),
                 "1 sphere beyond \\+-1e35 in 'x', 'y', 'z' or 'radius' dropped")
  expect_warning(rgl.lines(c(0, 1e40), c(0, 0), c(0, 0)), "2 vertices|1 vertex")
  # Labels too: one at 1e308 took the camera.
  expect_warning(rgl.texts(c(1e308, 0), c(0, 0), c(0, -1e300), c("far", "near")),
                 "2 labels beyond \\+-1e35 in 'x', 'y', 'z' dropped")
  expect_warning(text3d(1e308, 0, 0, "far"), "1 label beyond")
  y <- matrix(0, 3, 3)
  y[2, 2] <- -1e300
  expect_warning(rgl.surface(c(-3, -2, -1), c(-3, -2, -1), y, color = "blue", lit = FALSE),
                 "1 grid node beyond")
  # NA and Inf are still dropped silently, as in RGL.
  expect_silent(rgl.points(c(NA, Inf), c(0, 0), c(0, 0)))
  rgl.triangles(c(-1, 1, 0), c(-1, -1, 1), c(0, 0, 0), color = "red", lit = FALSE)
  sh <- rgl.scene()$shapes
  expect_true(all(is.finite(unlist(rgl.scene()$bbox))))
  img <- snapshot_pixels("beyond")
  expect_gt(share_of_colour(img, c(255, 0, 0), tol = 10), 0.02)
})

test_that("spheres too large for the imposters' single precision are drawn as meshes", {
  for (r in c(1e20, 1e30)) {
    local_device()
    rgl.spheres(0, 0, 0, radius = r, color = "green")
    img <- snapshot_pixels("huge-sphere")
    expect_gt(share_of_colour(img, c(0, 255, 0), tol = 120), 0.05)
    rgl.close()
  }
})

test_that("the memory estimate of spheres drawn as meshes is within 1.5x of what they take", {
  # The peak of adding and rendering them, against SphereSet::meshBytes().
  # /proc/self/clear_refs resets the peak (VmHWM) between the cases.
  res <- run_r_limited(c(status_mb_code,
    "rgl.open(width = 64, height = 64, offscreen = TRUE)",
    "f <- tempfile(fileext = '.png')",
    "cases <- list(list(n = 6e4, segments = 8, lit = TRUE, col = FALSE, tex = FALSE),",
    "  list(n = 8000, segments = 32, lit = TRUE, col = TRUE, tex = FALSE),",
    "  list(n = 8000, segments = 32, lit = FALSE, col = FALSE, tex = TRUE),",
    "  list(n = 400, segments = 128, lit = TRUE, col = FALSE, tex = FALSE))",
    "tex <- tempfile(fileext = '.png'); png::writePNG(array(0.5, c(8, 8, 3)), tex)",
    "for (k in cases) {",
    "  rgl.clear(); rgl.quality(spheres = 'mesh', segments = k$segments)",
    "  rgl.snapshot(f); invisible(gc()); base <- status_mb('VmRSS')",
    "  writeLines('5', '/proc/self/clear_refs')",
    "  x <- runif(k$n)",
    "  rgl.spheres(x, x, x, radius = 0.01, lit = k$lit, color = if (k$col) rainbow(k$n) else 'red',",
    "              texture = if (k$tex) tex)",
    "  rgl.snapshot(f)",
    "  measured <- (status_mb('VmHWM') - base) * 2^20",
    "  estimate <- rglvtk:::rglvtk_test_sphere_mesh_bytes(k$n, k$segments, k$lit, k$tex, k$col)",
    "  cat(sprintf('CASE %g x %d: estimate %.0f MB measured %.0f MB ratio %.2f\\n', k$n,",
    "              k$segments, estimate / 2^20, measured / 2^20, estimate / measured))",
    "}"), timeout = 300)
  expect_equal(res$status, 0, info = res$output)
  ratios <- as.numeric(regmatches(res$output, gregexpr("(?<=ratio )[0-9.]+", res$output,
                                                       perl = TRUE))[[1]])
  expect_length(ratios, 4)
  expect_true(all(ratios > 1 / 1.5 & ratios < 1.5), info = res$output)
})

test_that("spheres too many to draw as meshes are a clear error; the scene and quality stay", {
  res <- run_r_limited(c(
    "rgl.open(width = 64, height = 64, offscreen = TRUE)",
    "rgl.quality(spheres = 'mesh', segments = 256)",
    "x <- as.numeric(1:1e5); r <- tryCatch(rgl.spheres(x, x, x), error = conditionMessage)",
    "cat('MESH:', r, '\\n')",
    "rgl.quality(spheres = 'imposter', segments = 32)",
    "x <- as.numeric(1:1e6); rgl.spheres(x, x, x, radius = 0.1)",
    "r <- tryCatch(rgl.quality(spheres = 'mesh', segments = 64), error = conditionMessage)",
    "cat('QUALITY:', r, '\\n')",
    "cat('NOW:', rgl.quality()$spheres, rgl.quality()$segments, '\\n')",
    "r <- tryCatch(clipplanes3d(1, 0, 0, 0), error = conditionMessage)",
    "cat('CLIP:', r, '\\n')",
    "r <- tryCatch(writeOBJ(tempfile(fileext = '.obj')), error = conditionMessage)",
    "cat('OBJ:', r, '\\n')",
    "cat('SHAPES:', nrow(rgl.ids()), '\\n')",
    "f <- tempfile(fileext = '.png'); rgl.snapshot(f); cat('SNAPSHOT: ok\\n')"),
    limit_kb = 4e6, timeout = 120)
  expect_equal(res$status, 0, info = res$output)
  expect_match(res$output, paste0("MESH: 1e5 spheres drawn as meshes of 256 segments need about ",
                                  "4[0-9]{2} GB of memory, but only [0-9.]+ [MG]B are available"))
  expect_match(res$output, "QUALITY: 1e6 spheres drawn as meshes of 64 segments need about 2[0-9]{2} GB")
  expect_match(res$output, "NOW: imposter 32")
  expect_match(res$output, "CLIP: 1e6 spheres drawn as meshes of 32 segments need about")
  # The export's own estimate refuses it before the spheres are built.
  expect_match(res$output, "OBJ: the OBJ file of 5.6e8 vertices need about")
  expect_match(res$output, "SHAPES: 1 ")
  expect_match(res$output, "SNAPSHOT: ok")
  expect_no_match(res$output, "bad_alloc")
})
