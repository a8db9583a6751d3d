#' What a device spends on accuracy
#'
#' Each device has quality settings: how translucency is composited,
#' anti-aliasing, how spheres are drawn and how hard snapshots are
#' compressed. `rgl.quality()` with no arguments returns the current device's
#' settings; with a preset and/or single settings it changes them (and the
#' picture) and returns the previous settings invisibly, so they can be
#' restored. `rgl.open(quality = )` takes the same presets or a list.
#'
#' Presets:
#' * `"draft"`: translucency in stack order (fast, wrong where translucent
#'   shapes overlap), no anti-aliasing.
#' * `"default"`: exact translucency by depth peeling (at most 8 peels), no
#'   anti-aliasing, sphere imposters, PNG level 1.
#' * `"best"`: up to 100 peels, 3x supersampled snapshots, PNG level 6.
#'
#' Exact translucency needs depth peeling only where no cheaper exact method
#' exists: when the scene's one translucent shape is a surface over strictly
#' monotone grid values (a height field), drawn filled without per-face
#' colours, its triangles are sorted back to front for each view and drawn
#' in one pass -- the same picture as peeling, at any depth complexity
#' (`rgl.scene()$pipeline$ordered.surface` is then `TRUE`). Translucent
#' sprites, all parallel to the screen, are sorted likewise when they are the
#' scene's one translucent shape (`ordered.sprites`): a particle cloud of
#' 1e5 sprites then renders in about a tenth of the time of 8 peels.
#'
#' Whatever the settings, only what the scene calls for runs: depth peeling
#' only while a translucent shape is on the stack, fog shaders only in fogged
#' scenes on shapes with `fog = TRUE`, normals only for lit faces, texture
#' coordinates only with a texture. `rgl.scene()$pipeline` reports it.
#' `inst/bench/accuracy.R` measures what each setting costs in time and
#' gains in accuracy.
#'
#' @param preset `"draft"`, `"default"` or `"best"`, or `NULL` to start from
#'   the current settings.
#' @param transparency `"peel"` (exact, per pixel, whatever the order of the
#'   stack) or `"fifo"` (the thesis's stack order with a read-only depth
#'   buffer).
#' @param peels Maximum number of depth peels (1 to 1000); each peel adds one
#'   more layer of translucent surfaces composited exactly.
#' @param occlusion Peeling stops when fewer than this share of pixels
#'   changed in a peel (0 to 0.5; 0 is exact).
#' @param antialias `"none"`, `"fxaa"` (VTK's post-process, on screen too) or
#'   `"ssaa"` (supersampling: snapshots of offscreen devices are rendered
#'   `ssaa` times larger, point sizes, line widths and text with them, and
#'   averaged down; shown windows draw without it).
#' @param ssaa Supersampling factor, 2 to 4. The large frame is rendered in
#'   tiles of at most 1024 x 1024 pixels, each averaged down into the
#'   picture as it is read back, so a snapshot holds one tile and the
#'   picture whatever the factor and the window's size (a 5461 x 5461
#'   window at 3x adds about 0.2 GB while the snapshot renders), and the
#'   GL's largest frame (`GL_MAX_RENDERBUFFER_SIZE`, `GL_MAX_VIEWPORT_DIMS`,
#'   `GL_MAX_TEXTURE_SIZE`) does not limit the factor. Tiles look as the
#'   untiled frame would: each shows its part of every subscene's whole
#'   view, with sizes in pixels (points, lines, text, sprites) and
#'   backgrounds as in the whole frame. A snapshot uses less only when the
#'   memory available cannot hold one tile, with a warning naming `ssaa`
#'   at `rgl.open()`, `rgl.quality()` or the snapshot; the GL's buffers
#'   shrink back after the snapshot. `rgl.scene()$pipeline$snapshot.tiles`
#'   is the number of tiles the last supersampled snapshot took.
#' @param spheres `"imposter"` (exact, ray-cast per pixel) or `"mesh"`.
#' @param segments Segments around a mesh sphere (4 to 256; rings: half).
#' @param png zlib compression level of snapshots, 0 to 9.
#' @param lighting `"vertex"` (the default: RGL's lighting, computed at each
#'   vertex with a local viewer and interpolated across the faces, as rgl's
#'   OpenGL draws it) or `"pixel"` (the lights computed again at every pixel
#'   from the interpolated normal, with a viewer at infinity: highlights
#'   round even on coarse meshes, at a cost `inst/bench/accuracy.R` measures,
#'   but no longer rgl's pictures).
#' @return The settings before the call (a list), invisibly when changing them.
#' @examples
#' rgl.open(width = 128, height = 128, offscreen = TRUE)
#' old <- rgl.quality("best")
#' rgl.quality()$antialias
#' rgl.quality(spheres = "mesh", segments = 16)
#' do.call(rgl.quality, old)  # back to the settings before
#' rgl.close()
#' @export
rgl.quality <- function(preset = NULL, transparency = NULL, peels = NULL, occlusion = NULL,
                        antialias = NULL, ssaa = NULL, spheres = NULL, segments = NULL,
                        png = NULL, lighting = NULL) {
  changes <- list(transparency = transparency, peels = peels, occlusion = occlusion,
                  antialias = antialias, ssaa = ssaa, spheres = spheres, segments = segments,
                  png = png, lighting = lighting)
  changes <- changes[!vapply(changes, is.null, logical(1))]
  if (rglvtk_device_cur() == 0L) {
    # Checked before a device is opened for them: bad settings change nothing.
    wanted <- quality_preset(if (is.null(preset)) "default" else preset)
    wanted[names(changes)] <- changes
    check_quality(wanted)
    ensure_device()
  }
  current <- vtk_call(rglvtk_quality_get)
  if (is.null(preset) && length(changes) == 0L) return(current)
  settings <- if (is.null(preset)) current else quality_preset(preset)
  settings[names(changes)] <- changes
  vtk_call(rglvtk_quality_set, check_quality(settings))
  invisible(current)
}

quality_presets <- list(
  draft = list(transparency = "fifo", peels = 8L, occlusion = 0, antialias = "none",
               ssaa = 3L, spheres = "imposter", segments = 16L, png = 1L,
               lighting = "vertex"),
  default = list(transparency = "peel", peels = 8L, occlusion = 0, antialias = "none",
                 ssaa = 3L, spheres = "imposter", segments = 32L, png = 1L,
                 lighting = "vertex"),
  best = list(transparency = "peel", peels = 100L, occlusion = 0, antialias = "ssaa",
              ssaa = 3L, spheres = "imposter", segments = 64L, png = 6L,
              lighting = "vertex")
)

quality_preset <- function(preset) {
  if (is.list(preset)) return(utils::modifyList(quality_presets$default, preset))
  quality_presets[[check_choice(preset, "quality", names(quality_presets))]]
}

check_quality <- function(q) {
  known <- names(quality_presets$default)
  unknown <- setdiff(names(q), known)
  if (length(unknown)) {
    stop(sprintf("unknown quality setting %s; settings are %s",
                 paste0("'", unknown, "'", collapse = ", "), paste(known, collapse = ", ")),
         call. = FALSE)
  }
  list(transparency = check_choice(q$transparency, "transparency", c("peel", "fifo")),
       peels = check_count(q$peels, "peels", min = 1, max = 1000),
       occlusion = check_number(q$occlusion, "occlusion", 0, 0.5),
       antialias = check_choice(q$antialias, "antialias", c("none", "fxaa", "ssaa")),
       ssaa = check_count(q$ssaa, "ssaa", min = 2, max = 4),
       spheres = check_choice(q$spheres, "spheres", c("imposter", "mesh")),
       segments = check_count(q$segments, "segments", min = 4, max = 256),
       png = check_count(q$png, "png", min = 0, max = 9),
       lighting = check_choice(q$lighting, "lighting", c("vertex", "pixel")))
}
