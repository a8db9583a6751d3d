# rgl 1.0.1's own help-page examples (tests/testthat/examples/<topic>.R, extracted by
# tools/rgl-examples.R) and the driver both packages run them with: the test
# (test-rgl-examples.R) under rglvtk, the tool under rgl, so that the two pictures come
# from the same lines. Plain R: the tool sources this file without testthat.

# The prologue of every run: the same random numbers, rgl's devices opened at 256 x 256
# (a list r3dDefaults in the global environment overrides rgl's defaults, in both
# packages), and a null device for the base-graphics plots some examples draw.
example_seed <- 20261217L
example_window <- c(0, 0, 256, 256)

# An example's lines as they run: unchanged, except that rgl's own texture files
# (system.file("textures/x.png", package = "rgl")) become the test's textures of the
# same names, so that neither side needs the other package's files.
example_code <- function(path, texture_dir) {
  code <- readLines(path, warn = FALSE)
  pattern <- "system\\.file\\(\\s*\"textures/([A-Za-z0-9_.]+)\"\\s*,\\s*package\\s*=\\s*\"rgl\"\\s*\\)"
  matches <- regmatches(code, gregexpr(pattern, code))
  for (i in which(lengths(matches) > 0)) {
    for (m in unique(matches[[i]])) {
      file <- sub(pattern, "\\1", m)
      code[i] <- gsub(m, deparse(file.path(texture_dir, file)), code[i], fixed = TRUE)
    }
  }
  code
}

# Runs an example in a new environment; returns NULL or the error's message. The
# caller has loaded one of the two packages.
run_example <- function(path, texture_dir) {
  env <- new.env(parent = globalenv())
  set.seed(example_seed)
  grDevices::pdf(NULL)
  on.exit(grDevices::dev.off(), add = TRUE)
  code <- example_code(path, texture_dir)
  tryCatch({
    exprs <- parse(text = code, keep.source = FALSE)
    utils::capture.output(for (e in exprs) eval(e, env))
    NULL
  }, error = function(e) conditionMessage(e))
}
