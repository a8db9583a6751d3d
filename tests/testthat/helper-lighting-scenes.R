# Lit scenes that test-lighting.R draws with rglvtk and tools/lighting-references.R with
# rgl 1.0.1, on an open3d() device of 256 x 256 with rgl's default material and headlight:
# the code of each as text, so that both run exactly the same lines.

lighting_surface <- c(
  "x <- seq(-1, 1, length.out = 20)",
  "z <- outer(x, x, function(a, b) 0.6 * exp(-2 * (a^2 + b^2)) + 0.15 * a * b)",
  "surface3d(x, x, z, color = 'orange')")

lighting_scenes <- list(
  # Turned squarely to the viewer and the headlight: the local viewer keeps it pale.
  quad = c("quads3d(c(-1, 1, 1, -1), c(-1, -1, 1, 1), 0, color = 'orange')",
           "view3d(theta = 0, phi = 0)"),
  # Flat, lit from the side: one colour, its provoking (last) vertex's.
  `quad-flat` = c("quads3d(c(-1, 1, 1, -1), c(-1, -1, 1, 1), 0, color = 'orange',",
                  "        smooth = FALSE)",
                  "light3d(theta = 30, phi = 20)",
                  "view3d(theta = 0, phi = 0)"),
  `surface-top` = c(lighting_surface, "view3d(theta = 0, phi = 0)"),
  `surface-side` = c(lighting_surface, "view3d(theta = 30, phi = -50)"),
  `surface-low` = c(lighting_surface, "view3d(theta = -60, phi = -75)")
)

lighting_scene_code <- function(name) lighting_scenes[[name]]
