# rgl 1.0.1's help-page examples as tests: extracts them and renders their reference
# pictures with the real rgl (the Debian package r-cran-rgl) for
# tests/testthat/test-rgl-examples.R.
#
# Usage, from the top of the checkout:
#   Rscript tools/rgl-examples.R --extract        # rgl's Rd -> tests/testthat/examples/*.R
#   Rscript tools/rgl-examples.R --textures       # the test's own texture files
#   Rscript tools/rgl-examples.R [--only=a,b]     # references -> tests/testthat/ref/examples
#
# Each example runs in a fresh Rscript process under xvfb-run with the driver of
# tests/testthat/helper-examples.R (the test runs the same lines under rglvtk); every
# device it leaves open is saved as <topic>-<k>.png, k counting devices in the order
# they were opened. Rendered twice; kept only when both agree pixel for pixel. rgl and
# rglvtk never share a process.

source(file.path("tools", "reference-tools.R"))
source(file.path("tests", "testthat", "helper-examples.R"))
example_dir <- file.path("tests", "testthat", "examples")
texture_dir <- file.path(example_dir, "textures")
out_dir <- arg_value("out", file.path("tests", "testthat", "ref", "examples"))

# The help pages of the functions of the *3d issue (17), then of the issues after it:
# Rd names without ".Rd". play3d (movies, wall-clock timing), identify3d (waits for a
# person) and rglwidget (a browser) are left out.
example_topics <- c(
  "open3d", "scene", "snapshot", "primitives", "spheres", "texts", "sprites", "surface3d",
  "abclines", "planes", "arrow3d", "polygon3d", "triangulate", "cylinder3d", "ellipse3d",
  "plot3d", "persp3d", "persp3d.function", "decorate3d", "aspect3d", "axes3d", "bbox",
  "grid3d", "bgplot3d", "bg", "material", "viewpoint", "par3d", "observer3d",
  # Meshes, transforms, reading and writing, animation and picking (issues 18-20).
  "mesh3d", "cube3d", "shade3d", "shapelist3d", "addNormals", "mergeVertices",
  "subdivision3d", "matrices", "extrude3d", "turn3d", "readSTL", "writeOBJ", "writePLY",
  "spin3d", "par3dinterp", "select3d", "selectpoints3d", "callbacks",
  # Reading objects back: rgl.attrib() and friends; rgl 1.0.1 functions added later.
  "attributes", "rgl.attrib.info", "facing3d",
  # rgl exports of issue 17 written over the meshes and shapes (helper rexports).
  "GramSchmidt", "as.triangles3d", "as.tmesh3d", "getBoundary3d", "clipMesh3d",
  "contourLines3d", "arc3d", "pch3d")
# Left out: light.Rd, whose example animates with play3d() for 2 s of wall-clock time, so
# its last frame (the picture) depends on the timing. test-lighting.R runs that example;
# tests/testthat/threed/light3d-volcano.R draws one of its frames for a picture test.

extract_examples <- function() {
  db <- tools::Rd_db("rgl")
  version <- as.character(utils::packageVersion("rgl"))
  dir.create(example_dir, showWarnings = FALSE)
  for (topic in example_topics) {
    rd <- db[[paste0(topic, ".Rd")]]
    if (is.null(rd)) stop("rgl has no help page ", topic)
    file <- tempfile(fileext = ".R")
    # \dontrun parts stay comments (they are not run by example() either).
    tools::Rd2ex(rd, file, commentDontrun = TRUE, commentDonttest = FALSE)
    body <- readLines(file)
    body <- body[!grepl("^### (Name|Title|Aliases|Keywords|\\*\\*)", body)]
    header <- c(sprintf("# The examples of rgl %s's help page %s.Rd, unchanged (GPL, by rgl's",
                        version, topic),
                "# authors), run by test-rgl-examples.R. Extracted by tools/rgl-examples.R.")
    writeLines(c(header, body), file.path(example_dir, paste0(topic, ".R")))
  }
  cat(length(example_topics), "examples extracted\n")
}

# Textures of our own under the names rgl's examples use: an evening sky with a sun
# (sunsleep.png), a world map of sorts (worldsmall.png, 2:1) and a soft round particle
# with alpha (particle.png).
make_textures <- function() {
  dir.create(texture_dir, showWarnings = FALSE)
  n <- 128
  u <- matrix((seq_len(n) - 0.5) / n, n, n, byrow = TRUE)
  v <- matrix((seq_len(n) - 0.5) / n, n, n)
  sun <- sqrt((u - 0.5)^2 + (v - 0.62)^2) < 0.12
  sky <- array(0, c(n, n, 3))
  sky[, , 1] <- 0.15 + 0.8 * v
  sky[, , 2] <- 0.1 + 0.35 * v
  sky[, , 3] <- 0.45 - 0.3 * v
  for (k in 1:3) sky[, , k][sun] <- c(1, 0.9, 0.4)[k]
  png::writePNG(sky, file.path(texture_dir, "sunsleep.png"))

  lon <- matrix(seq(-pi, pi, length.out = 2 * n), n, 2 * n, byrow = TRUE)
  lat <- matrix(seq(pi / 2, -pi / 2, length.out = n), n, 2 * n)
  land <- sin(3 * lon) * cos(2 * lat) + 0.6 * cos(5 * lon + 1) * sin(3 * lat) > 0.35
  map <- array(0, c(n, 2 * n, 3))
  map[, , 1] <- ifelse(land, 0.2, 0.1)
  map[, , 2] <- ifelse(land, 0.6, 0.3)
  map[, , 3] <- ifelse(land, 0.15, 0.75)
  ice <- abs(lat) > 1.3
  for (k in 1:3) map[, , k][ice] <- 0.95
  png::writePNG(map, file.path(texture_dir, "worldsmall.png"))

  m <- 64
  r <- sqrt(outer((seq_len(m) - 0.5) / m - 0.5, (seq_len(m) - 0.5) / m - 0.5,
                  function(a, b) a^2 + b^2))
  particle <- array(1, c(m, m, 4))
  particle[, , 4] <- pmax(0, 1 - 2 * r)^2
  png::writePNG(particle, file.path(texture_dir, "particle.png"))
  cat("textures written to", texture_dir, "\n")
}

driver_code <- function(script, dir) {
  c("options(rgl.useNULL = FALSE, warn = 1)",
    "suppressPackageStartupMessages(library(rgl))",
    sprintf("source(%s)", deparse(normalizePath(file.path("tests", "testthat",
                                                          "helper-examples.R")))),
    "assign('r3dDefaults', list(windowRect = example_window), envir = globalenv())",
    sprintf("err <- run_example(%s, %s)", deparse(normalizePath(script)),
            deparse(normalizePath(texture_dir))),
    "if (!is.null(err)) cat('example error:', err, '\\n')",
    "devs <- sort(rgl.dev.list())",
    "for (k in seq_along(devs)) {",
    "  set3d(devs[k])",
    "  want <- par3d('windowRect'); want <- want[3:4] - want[1:2]",
    # The window may take a moment to reach its size.
    "  for (i in 1:50) if (all(par3d('viewport')[3:4] == want)) break else Sys.sleep(0.1)",
    sprintf("  rgl.snapshot(file.path(%s, sprintf('%%d.png', k)))", deparse(dir)),
    "}",
    "cat('rendered', length(devs), 'devices\\n')")
}

# Renders one example twice into temporary directories; writes out_dir/<topic>-<k>.png
# when both runs agree. TRUE on success (also for an example that opens no device).
render_example <- function(topic) {
  started <- Sys.time()
  script <- file.path(example_dir, paste0(topic, ".R"))
  run <- function() {
    dir <- tempfile("example-")
    dir.create(dir)
    driver <- tempfile(fileext = ".R")
    writeLines(driver_code(script, dir), driver)
    output <- suppressWarnings(system2(
      "xvfb-run", c("-a", "-s", shQuote("-screen 0 1280x1024x24"),
                    file.path(R.home("bin"), "Rscript"), "--vanilla", shQuote(driver)),
      stdout = TRUE, stderr = TRUE, timeout = 300))
    errors <- grep("^example error:", output, value = TRUE)
    if (length(errors)) cat("   ", errors, sep = "\n    ")
    if (!any(grepl("^rendered [0-9]+ devices", output))) {
      cat(paste0("    ", utils::tail(output, 15)), sep = "\n")
      return(NULL)
    }
    sort(list.files(dir, full.names = TRUE))
  }
  ok <- FALSE
  for (attempt in 1:3) {
    first <- run()
    second <- run()
    if (is.null(first) || is.null(second)) break
    ok <- length(first) == length(second) &&
      all(mapply(function(a, b) identical(png::readPNG(a), png::readPNG(b)), first, second))
    if (ok) break
    cat(sprintf("    %s: two renderings differ, again\n", topic))
  }
  if (ok) {
    unlink(Sys.glob(file.path(out_dir, paste0(topic, "-*.png"))))
    for (k in seq_along(first)) {
      file.copy(first[k], file.path(out_dir, sprintf("%s-%d.png", topic, k)), overwrite = TRUE)
    }
  }
  cat(sprintf("%-20s %-6s %5.1f s  %d picture(s)\n", topic, if (ok) "ok" else "FAILED",
              as.numeric(Sys.time() - started, units = "secs"), if (ok) length(first) else 0L))
  ok
}

if ("--extract" %in% args) {
  extract_examples()
} else if ("--textures" %in% args) {
  make_textures()
} else {
  require_reference_tools()
  dir.create(out_dir, recursive = TRUE, showWarnings = FALSE)
  topics <- if (is.null(only)) example_topics else only
  results <- vapply(topics, render_example, logical(1))
  cat(sprintf("%d rendered, %d failed\n", sum(results), sum(!results)))
  quit(status = if (all(results)) 0 else 1)
}
