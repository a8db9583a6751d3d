# After rgl 0.64-13 man/spheres.Rd (radius = .2) and its 0.7x form (random radii): ten
# spheres in rainbow colours, then ten larger ones with random radii.
# Exercises: rgl.clear(); rgl.spheres with one radius for all, and with a radius and a
# colour per sphere; the default light of a new device.

set.seed(10)
rgl.clear()
rgl.spheres(rnorm(10), rnorm(10), rnorm(10), radius = .2, color = rainbow(10))
rgl.spheres(rnorm(10), rnorm(10), rnorm(10), radius = runif(10), color = rainbow(10))
