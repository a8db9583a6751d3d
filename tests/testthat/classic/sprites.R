# After rgl 0.64-13 man/sprites.Rd: 500 soft particles in rainbow colours, and (as
# rgl.sprites without a texture draws) a few plain square sprites.
# Exercises: rgl.clear(); rgl.sprites with color = rainbow(100) recycled, lit = FALSE,
# textype = "alpha" and a greyscale particle texture, alpha = .2; rgl.sprites with no
# texture, radius = 0.25, lit = FALSE.

set.seed(500)
rgl.clear()
rgl.sprites(rnorm(500), rnorm(500), rnorm(500), color = rainbow(100), lit = FALSE,
            textype = "alpha", texture = file.path(texture_dir, "particle.png"),
            alpha = .2)
rgl.sprites(c(-2, 2, 2, -2), c(-2, -2, 2, 2), c(0, 0, 0, 0), radius = 0.25,
            color = "white", lit = FALSE)
