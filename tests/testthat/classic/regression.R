# After rgl 0.64-13 demo/regression.r (Daniel Adler): 100 noisy observations of a
# product model y = (3 + 0.02 x)(8 + 0.01 z) as dusty textured spheres, the model as a
# translucent blue surface and its outline as a red line quad, inside a bounding box,
# in front of a green wire "holo" background sphere.
# Exercises: rgl.clear() and rgl.clear(type = "lights"); rgl.bg(sphere = TRUE, color =
# c("black", "green"), lit = FALSE, size = 2, alpha = 0.2, back = "lines"); rgl.light();
# rgl.bbox() with defaults; rgl.spheres with color = "gray", specular = "green", a
# texture with texmipmap = T and texminfilter = "linear.mipmap.linear"; rgl.surface
# with y an outer-product matrix, alpha = 0.5, shininess = 128; rgl.quads drawn as lines
# on both sides (front = "lines", back = "lines"), size = 5, lit = F.

show_regression <- function(n = 100, xa = 3, za = 8, xb = 0.02, zb = 0.01,
                            xlim = c(0, 100), zlim = c(0, 100)) {
  rgl.clear()
  rgl.clear(type = "lights")
  rgl.bg(sphere = TRUE, color = c("black", "green"), lit = FALSE, size = 2, alpha = 0.2,
         back = "lines")
  rgl.light()
  rgl.bbox()

  # Observations: uniform design, normal errors in both factors.
  x <- runif(n, min = xlim[1], max = xlim[2])
  z <- runif(n, min = zlim[1], max = zlim[2])
  y <- (xa + xb * x) * (za + zb * z) + rnorm(n, sd = 3) + rnorm(n, sd = 2)
  rgl.spheres(x, y, z, color = "gray", radius = 1.5, specular = "green",
              texture = file.path(texture_dir, "bump_dust.png"), texmipmap = T,
              texminfilter = "linear.mipmap.linear")

  # The model on a 100 x 100 grid.
  gx <- seq(xlim[1], xlim[2], length.out = 100)
  gz <- seq(zlim[1], zlim[2], length.out = 100)
  rgl.surface(gx, gz, (xa + gx * xb) %*% t(za + gz * zb), color = "blue", alpha = 0.5,
              shininess = 128)

  # The model's values at the four corners of the design, joined as one quad outline.
  cx <- c(xlim[1], xlim[2], xlim[2], xlim[1])
  cz <- c(zlim[1], zlim[1], zlim[2], zlim[2])
  rgl.quads(cx, (xa + cx * xb) * (za + cz * zb), cz, color = "red", size = 5,
            front = "lines", back = "lines", lit = F)
}

set.seed(4711)
show_regression()
