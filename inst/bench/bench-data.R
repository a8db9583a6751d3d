# The benchmark's data, written once as raw doubles into `data_dir` and read by
# every implementation (bench-case.R, rawvtk.cpp). bench.R and first-frame.R
# both write it through here, so their seeds and sizes cannot drift apart.
write_data <- function(data_dir) {
  write_doubles <- function(name, x) {
    writeBin(as.double(x), file.path(data_dir, paste0(name, ".bin")))
  }
  set.seed(1)
  n <- 1e6
  write_doubles("points-x", rnorm(n)); write_doubles("points-y", rnorm(n))
  write_doubles("points-z", rnorm(n))
  n <- 1e4
  write_doubles("spheres-x", runif(n)); write_doubles("spheres-y", runif(n))
  write_doubles("spheres-z", runif(n)); write_doubles("spheres-r", runif(n, 0.005, 0.02))
  write_doubles("spheres-rgb", matrix(runif(3 * n), n, 3))
  g <- seq(-3, 3, length.out = 500)
  write_doubles("surface-x", g); write_doubles("surface-y", g)
  write_doubles("surface-z", outer(g, g, function(a, b) sin(a) * cos(b) + 0.1 * a * b))
  write_doubles("volcano-z", datasets::volcano)
  n <- 1e7
  write_doubles("memory-x", rnorm(n)); write_doubles("memory-y", rnorm(n))
  write_doubles("memory-z", rnorm(n))
}
