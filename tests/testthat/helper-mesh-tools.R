# Values rgl 1.0.1 computed for the mesh tools and arcs (tools/rexports-rgl-values.R);
# helper-mesh-sets.R has the numbering-free views of a mesh to compare them with.
rexports_rgl <- readRDS(test_path("ref", "rexports-rgl.rds"))

local_device_tools <- function(env = parent.frame()) {
  id <- open3d(windowRect = c(0, 0, 128, 128), offscreen = TRUE)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) close3d(id), envir = env)
  id
}
