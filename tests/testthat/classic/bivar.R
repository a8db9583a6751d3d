# After rgl 0.64-13 demo/bivar.r (bivariate kernel density, Daniel Adler): 50 normal
# pairs as spheres on the floor, their kernel density estimate (sm::sm.density) as a
# translucent red surface and the true normal density as a wire surface above it.
# Exercises: require(sm); rgl.clear() of shapes, type = "bbox" and type = "lights";
# rgl.bg(color = "#887777"); the headlight rgl.light(); rgl.spheres(radius = 0.1,
# color = ); rgl.surface with y a 40 x 40 matrix, alpha = 0.5; rgl.surface with
# front = "lines".

if (require(sm, quietly = TRUE)) {
  n <- 50
  ngrid <- 40
  set.seed(31415)
  x <- rnorm(n)
  z <- rnorm(n)

  # The estimate on a 40 x 40 grid over the data's range, and the density it estimates.
  estimate <- sm.density(cbind(x, z), display = "none", ngrid = ngrid)$estimate
  xgrid <- seq(min(x), max(x), length.out = ngrid)
  zgrid <- seq(min(z), max(z), length.out = ngrid)
  truth <- dnorm(xgrid) %*% t(dnorm(zgrid))

  yscale <- 20
  rgl.clear()
  rgl.clear(type = "bbox")
  rgl.clear(type = "lights")
  rgl.bg(color = "#887777")
  rgl.light()

  rgl.spheres(x, rep(0, n), z, radius = 0.1, color = "#CCCCFF")
  rgl.surface(xgrid, zgrid, estimate * yscale, color = "#FF2222", alpha = 0.5)
  rgl.surface(xgrid, zgrid, truth * yscale, color = "#CCCCFF", front = "lines")
}
