# shade3d() of a mesh of about 1e6 triangles over 5e5 shared vertices: time to add it
# (R checks + the C++ shape), to render the first frame, and the process's peak memory,
# against triangles3d() of the same triangles expanded in R.
# Run: Rscript inst/bench/mesh.R [mesh|triangles]
library(rglvtk)
what <- if (length(commandArgs(TRUE))) commandArgs(TRUE)[1] else "mesh"
peak_mb <- function() {
  s <- readLines("/proc/self/status")
  as.numeric(gsub("[^0-9]", "", grep("^VmHWM", s, value = TRUE))) / 1024
}
k <- 708
g <- expand.grid(i = seq_len(k), j = seq_len(k))
vb <- rbind(g$i / k, g$j / k, sin(g$i / 50) * cos(g$j / 50) / 4, 1)
node <- function(i, j) i + k * (j - 1)
ij <- expand.grid(i = seq_len(k - 1), j = seq_len(k - 1))
a <- node(ij$i, ij$j); b <- node(ij$i + 1, ij$j); c <- node(ij$i + 1, ij$j + 1); d <- node(ij$i, ij$j + 1)
it <- matrix(rbind(a, b, c, a, c, d), nrow = 3)
mesh <- tmesh3d(vb, it)
open3d(windowRect = c(0, 0, 512, 512), offscreen = TRUE)
snapshot3d(tempfile(fileext = ".png"))
gc(); base <- peak_mb()
if (what == "mesh") {
  add <- system.time(shade3d(mesh, color = "orange"))[["elapsed"]]
} else {
  v <- vb[1:3, as.vector(it)]
  add <- system.time(triangles3d(v[1, ], v[2, ], v[3, ], color = "orange"))[["elapsed"]]
}
first <- system.time(snapshot3d(tempfile(fileext = ".png")))[["elapsed"]]
again <- system.time(snapshot3d(tempfile(fileext = ".png")))[["elapsed"]]
cat(sprintf("%-9s %d triangles, %d vertices: add %.2f s, first render %.2f s, next %.2f s, peak memory +%.0f MB\n",
            what, ncol(it), ncol(vb), add, first, again, peak_mb() - base))
