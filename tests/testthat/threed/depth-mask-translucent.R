# Translucent shapes store their depth unless depth_mask = FALSE (rgl 1.0.1's
# Material::beginUse), after their faces are put back to front by their centres (rgl's
# Subscene::renderZsort): two additive (blend = c("src_alpha", "one")) translucent quads,
# one call, the nearer given first, cross in an X seen from above. The farther is drawn
# first and stores its depth, so the half of the nearer that lies behind it is hidden.
# The same pair on the right with depth_mask = FALSE adds up everywhere.
view3d(0, -70, fov = 0)
bg3d("black")
for (x0 in c(-1.1, 1.1)) {
  quads3d(x0 + c(-0.9, 0.9, 0.9, -0.9, -0.9, 0.9, 0.9, -0.9), rep(c(-1, -1, 1, 1), 2),
          c(0.6, -0.6, -0.6, 0.6, -0.65, 0.55, 0.55, -0.65),
          col = rep(c("green", "red"), each = 4), alpha = 0.6, lit = FALSE,
          blend = c("src_alpha", "one"), depth_mask = x0 < 0)
}
