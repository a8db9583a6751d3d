# Issue 31: mesh files that anybody may have made. Each file of the seed
# corpus (ref/untrusted/, written by tools/untrusted-corpus.R) once crashed
# R, read heap memory or failed unclearly; each must give the right mesh or
# an error naming the file. They are read in a child process, where a
# crash is a failed test rather than the end of the run. Then: the readers'
# time is linear in the size, and Ctrl-C stops them.

corpus <- normalizePath(test_path("ref", "untrusted"))

# Each file's outcome in a child process: list(mesh = ...) or list(error = ...).
read_in_child <- function(files) {
  out <- tempfile(fileext = ".rds")
  code <- c(
    sprintf("files <- c(%s)", paste0('"', files, '"', collapse = ", ")),
    "read <- function(f) switch(tools::file_ext(sub('-obj[.]txt$', '.obj', f)), ply = readPLY(f), obj = readOBJ(f),",
    "                           stl = readSTL(f, plot = FALSE))",
    "res <- lapply(files, function(f) tryCatch(list(mesh = read(f)),",
    "                                          error = function(e) list(error = conditionMessage(e))))",
    sprintf("saveRDS(setNames(res, basename(files)), '%s')", out))
  r <- run_r(code)
  expect_identical(r$status, 0L, info = r$output)
  readRDS(out)
}

square_vb <- rbind(c(0, 1, 1, 0), c(0, 0, 1, 1), c(0, 0, 0, 0), 1)
square_it <- cbind(c(1L, 2L, 3L), c(1L, 3L, 4L))

test_that("every PLY file of the seed corpus reads as the square, or fails naming the file", {
  files <- dir(corpus, pattern = "\\.ply$", full.names = TRUE)
  expect_gte(length(files), 17)
  res <- read_in_child(files)
  must_fail <- c("count-1e1.ply", "count-0x3.ply", "end-header-no-line-end.ply")
  for (name in setdiff(names(res), must_fail)) {
    m <- res[[name]]$mesh
    expect_false(is.null(m), info = paste(name, res[[name]]$error))
    expect_equal(m$vb, square_vb, info = name)
    expect_equal(m$it, square_it, info = name)
    # Texture coordinates come from the vertices' u and v, read in bounds.
    if (grepl("texcoords|valid", name)) expect_equal(m$texcoords, square_vb[1:2, ], info = name)
  }
  for (name in must_fail[1:2]) {
    expect_match(res[[name]]$error, sprintf("^'con' \\(\"%s\"\\): header line 3", file.path(corpus, name)))
    expect_match(res[[name]]$error, "in decimal digits")
  }
  expect_match(res[["end-header-no-line-end.ply"]]$error, "^'con' .*\"end_header\" line has no line end")
})

test_that("an element of no properties costs nothing, whatever its count", {
  f <- file.path(corpus, "element-no-properties-huge-count.ply")
  expect_lt(system.time(m <- readPLY(f))[["elapsed"]], 1)
  expect_equal(m$it, square_it)
})

test_that("STL files of the seed corpus: counts of 2^31 and more are clear errors, any header reads", {
  res <- read_in_child(dir(corpus, pattern = "\\.stl$", full.names = TRUE))
  for (name in c("valid-binary.stl", "valid-ascii.stl", "stl-header-embedded-nul.stl")) {
    expect_equal(nrow(res[[name]]$mesh), if (name == "valid-ascii.stl") 6 else 3, info = name)
  }
  expect_match(res[["stl-count-2e31.stl"]]$error,
               "^'con' \\(.*stl-count-2e31.stl\"\\): the binary STL header counts 2147483648 triangles")
  expect_match(res[["stl-count-2e32-1.stl"]]$error, "counts 4294967295 triangles, which need 214748364834 bytes")
})

test_that("the OBJ seed reads with its texture coordinates and normal", {
  m <- read_in_child(file.path(corpus, "valid-obj.txt"))[[1]]$mesh
  expect_equal(m$vb, square_vb)
  expect_equal(m$texcoords, square_vb[1:2, ])
  expect_equal(m$normals, matrix(c(0, 0, 1), 3, 4))
})

# ---- time linear in the size -----------------------------------------------

# The least of 3 timings of read(file), for files of `size` and 2 x `size`
# made by make(size): doubling the size may at most about double the time
# (2.5 x, plus 0.1 s of noise); the old quadratic readers took 4 x.
expect_linear <- function(make, read, size) {
  small <- make(size)
  large <- make(2 * size)
  on.exit(unlink(c(small, large)))
  time <- function(f) min(replicate(3, system.time(read(f), gcFirst = TRUE)[["elapsed"]]))
  # A second try when the first looks quadratic: another process may have
  # had the CPU during one of the timings.
  for (attempt in 1:2) {
    t1 <- time(small)
    t2 <- time(large)
    if (t2 < 2.5 * t1 + 0.1) break
  }
  expect_lt(t2, 2.5 * t1 + 0.1, label = sprintf("%.3f s for 2 x the size of %.3f s", t2, t1))
}

stl_text_file <- function(bytes) {
  nf <- round(bytes / 150)
  v <- sprintf("vertex %.6f %.6f %.6f", (1:(3 * nf)) / 7, 0.5, 0.25)
  f <- tempfile(fileext = ".stl")
  writeLines(c("solid t", rbind("facet normal 0 0 1", "outer loop", matrix(v, 3), "endloop", "endfacet"),
               "endsolid t"), f)
  f
}

# One face of n corners (2 bytes each) on three vertices.
obj_long_face <- function(bytes) {
  f <- tempfile(fileext = ".obj")
  writeLines(c("v 0 0 0", "v 1 0 0", "v 0 1 0", paste0("f ", strrep("1 2 3 ", round(bytes / 6)))), f)
  f
}

ply_text_file <- function(bytes) {
  nv <- round(bytes / 50)
  f <- tempfile(fileext = ".ply")
  writeLines(c("ply", "format ascii 1.0", sprintf("element vertex %d", nv), "property float x",
               "property float y", "property float z", sprintf("element face %d", nv),
               "property list uchar int vertex_indices", "end_header",
               sprintf("%.5f 0.5 0.25", (1:nv) / 7), sprintf("3 0 %d %d", (1:nv) %% nv, (2:(nv + 1)) %% nv)), f)
  f
}

test_that("ASCII STL, a long OBJ face line and ASCII PLY read in time linear in their size", {
  expect_linear(stl_text_file, function(f) readSTL(f, plot = FALSE), 8e6)
  # 8 and 16 MB: both sizes' index vectors above glibc's mmap threshold, so
  # both pay the fresh pages' first touch (at 2 and 4 MB only the larger did,
  # 6.7 x the time under load). The old reader took 36 s at 2 MB.
  expect_linear(obj_long_face, readOBJ, 8e6)
  expect_linear(ply_text_file, readPLY, 4e6)
})

test_that("a 50 MB ASCII STL file reads in seconds", {
  f <- stl_text_file(50e6)
  on.exit(unlink(f))
  expect_gt(file.size(f), 45e6)
  elapsed <- system.time(v <- readSTL(f, plot = FALSE))[["elapsed"]]
  expect_equal(nrow(v), 3 * round(50e6 / 150))
  expect_lt(elapsed, 10)
})

# ---- Ctrl-C ----------------------------------------------------------------

test_that("the readers stop at Ctrl-C, as an R interrupt", {
  on.exit(rglvtk:::rglvtk_test_raise_interrupt_at(0))
  interrupted <- function(expr) {
    rglvtk:::rglvtk_test_raise_interrupt_at(3)   # SIGINT at the third check
    tryCatch({
      expr
      "finished"
    }, interrupt = function(e) "interrupted")
  }
  # 2^18 rows or lines: more than three checks' worth (one each 2^16).
  ply <- ply_text_file(50 * 2^18)
  stl <- stl_text_file(150 * 2^17)
  obj <- obj_long_face(6 * 2^17)
  on.exit(unlink(c(ply, stl, obj)), add = TRUE)
  expect_identical(interrupted(readPLY(ply)), "interrupted")
  expect_identical(interrupted(readSTL(stl, plot = FALSE)), "interrupted")
  expect_identical(interrupted(readOBJ(obj)), "interrupted")
  rglvtk:::rglvtk_test_raise_interrupt_at(0)
  expect_s3_class(readPLY(ply), "mesh3d")   # disarmed: no Ctrl-C
})

test_that("a real SIGINT stops a long OBJ scan within seconds", {
  marker <- tempfile()
  out <- tempfile(fileext = ".rds")
  f <- obj_long_face(60e6)   # some 10 s of reading
  on.exit(unlink(c(f, marker, out)))
  script <- tempfile(fileext = ".R")
  writeLines(c("library(rglvtk)", sprintf("lines <- readLines('%s')", f),
               sprintf("writeLines(as.character(Sys.getpid()), '%s')", marker),
               "r <- tryCatch({ rglvtk:::rglvtk_read_obj(lines); 'finished' },",
               "              interrupt = function(e) 'interrupted')",
               sprintf("saveRDS(list(r = r, at = Sys.time()), '%s')", out)), script)
  system2(file.path(R.home("bin"), "Rscript"), c("--vanilla", shQuote(script)), wait = FALSE,
          stdout = FALSE, stderr = FALSE)
  expect_true(wait_until(function() file.exists(marker) && length(readLines(marker)) == 1, 60))
  pid <- as.integer(readLines(marker))
  on.exit(tools::pskill(pid, tools::SIGKILL), add = TRUE)
  Sys.sleep(0.5)
  sent <- Sys.time()
  tools::pskill(pid, tools::SIGINT)
  expect_true(wait_until(function() file.exists(out) && !process_exists(pid), 20))
  res <- readRDS(out)
  expect_identical(res$r, "interrupted")
  expect_lt(as.numeric(difftime(res$at, sent, units = "secs")), 2)
})
