#' Remove objects from the scene
#'
#' `rgl.pop()` removes the most recently added object of a kind (the thesis's
#' undo); `rgl.clear()` removes all of them. Both act on the current device,
#' and open one when none is open, as RGL as shipped did (nearly every classic
#' script starts with `rgl.clear()`; the thesis's text has no such rule). The
#' view re-frames to the remaining shapes.
#'
#' @param type Which objects: `"shapes"`, `"lights"` or `"bbox"` (the
#'   bounding-box decoration; classic RGL's name `"bboxdeco"` works too), or
#'   `"all"` for all three (`rgl.clear("all")` resets the viewpoint too, as
#'   classic RGL did), by partial match (`"shape"` works). A vector
#'   acts on each. `rgl.clear()` also takes classic RGL's `"viewpoint"`
#'   (back to the default viewpoint) and `"material"` (nothing to do: a
#'   material never persists between calls).
#' @param id For `rgl.pop()`: ids of shapes or lights (from [rgl.ids()]) to
#'   remove wherever they are on their stack, as classic RGL's
#'   `rgl.pop(id = )`; the default 0 removes the top of the stack of `type`.
#' @return `NULL`, invisibly. Popping an empty stack warns "stack is empty",
#'   an id that is not in the scene "no shape or light with id".
#' @seealso [rgl.ids()], [rgl.scene()]
#' @examples
#' rgl.open(width = 128, height = 128, offscreen = TRUE)
#' rgl.points(1:3, 1:3, 1:3)
#' rgl.triangles(c(0, 1, 0), c(0, 0, 1), c(0, 0, 0))
#' rgl.pop()                 # removes the triangles
#' nrow(rgl.ids())           # 1
#' rgl.clear(c("shapes", "lights"))
#' rgl.clear("all")          # classic RGL's spelling: shapes, lights and bbox
#' rgl.close()
#' @export
rgl.pop <- function(type = "shapes", id = 0) {
  types <- check_scene_types(type)
  if (!is.numeric(id) || length(id) == 0L || anyNA(id) || any(id != round(id)) || any(id < 0) ||
      any(id > .Machine$integer.max)) {
    stop_arg("id", "must be whole numbers >= 0 (0: the top of the stack)")
  }
  ensure_device()
  id <- as.integer(id[id != 0])
  if (length(id)) {
    # Classic RGL's rgl.pop(id = ): those objects, wherever they are.
    missing <- id[!vapply(id, function(one) vtk_call(rglvtk_pop_id, one), logical(1))]
    if (length(missing)) {
      warning(sprintf("no shape or light with id %s", paste(missing, collapse = ", ")),
              call. = FALSE)
    }
    return(invisible(NULL))
  }
  for (t in types) {
    if (!vtk_call(rglvtk_pop, t)) {
      warning(if (t == "bbox") "there is no bbox to remove" else
        sprintf("stack is empty: no %s to remove", t), call. = FALSE)
    }
  }
  invisible(NULL)
}

#' @rdname rgl.pop
#' @export
rgl.clear <- function(type = "shapes") {
  types <- check_scene_types(type, extra = c("viewpoint", "material"))
  # Classic RGL's "all" names every kind, the viewpoint too.
  if (is.character(type) && "all" %in% type) types <- union(types, "viewpoint")
  ensure_device()
  for (t in setdiff(types, c("viewpoint", "material"))) vtk_call(rglvtk_clear, t)
  if ("viewpoint" %in% types) rgl.viewpoint()
  invisible(NULL)
}

#' Ids of the objects in the scene
#'
#' @inheritParams rgl.pop
#' @return A data frame with columns `id` and `type` (the kind of object:
#'   `"points"`, `"lines"`, `"triangles"`, `"quads"`, ... or `"light"`), one
#'   row per object, oldest first.
#' @examples
#' rgl.open(width = 64, height = 64, offscreen = TRUE)
#' rgl.points(0, 0, 0)
#' rgl.ids()
#' rgl.ids("lights")
#' rgl.close()
#' @export
rgl.ids <- function(type = "shapes") {
  types <- check_scene_types(type)
  ensure_device()
  s <- vtk_call(rglvtk_scene)
  parts <- lapply(types, function(t) switch(t,
    shapes = data.frame(id = s$shapes$id, type = s$shapes$kind, stringsAsFactors = FALSE),
    lights = data.frame(id = s$lights$id, type = rep("light", length(s$lights$id)),
                        stringsAsFactors = FALSE),
    bbox = data.frame(id = integer(), type = character(), stringsAsFactors = FALSE)))
  out <- do.call(rbind, parts)
  rownames(out) <- NULL
  out
}

#' Describe the current device's scene
#'
#' A plain list that says what the current device holds: the basis of
#' tests and a quick way to inspect a scene.
#'
#' @return A list with
#'   * `device`: `id`, `width`, `height`, `offscreen` and `actors` (VTK actors
#'     drawing shapes; faces with differing front and back sides take two);
#'   * `subscene`: the id of the current subscene, which the rest describes
#'     (see [newSubscene3d()]);
#'   * `viewpoint`: `theta`, `phi`, `fov`, `zoom`, `interactive`, and rgl
#'     1.x's `userMatrix` (4 x 4; VTK's own mouse styles turn the view
#'     through it) and `scale`;
#'   * `background`: `color` (RGB in \[0, 1\]);
#'   * `shapes`: a data frame with `id`, `kind`, `vertices` and `primitives`
#'     drawn, `dropped` (primitives with non-finite coordinates), `translucent`
#'     and `lit`;
#'   * `lights`: a data frame with `id`, `theta`, `phi`, `viewpoint.rel`,
#'     `finite` (a point light, as rgl's flag is called) and `x`, `y`, `z`
#'     (a point light's position, `NA` for a directional light);
#'   * `bounds`: the data bounding box `c(xmin, xmax, ymin, ymax, zmin, zmax)`,
#'     or `NULL` for a scene without shapes.
#' @examples
#' rgl.open(width = 64, height = 64, offscreen = TRUE)
#' rgl.points(c(0, 1, NA), c(0, 2, 1), c(0, 3, 1))
#' s <- rgl.scene()
#' s$shapes
#' s$bounds
#' rgl.close()
#' @export
rgl.scene <- function() {
  ensure_device()
  s <- vtk_call(rglvtk_scene)
  s$shapes <- as.data.frame(s$shapes, stringsAsFactors = FALSE)
  s$lights <- as.data.frame(s$lights, stringsAsFactors = FALSE, check.names = FALSE)
  s
}

# Classic RGL's names: "bboxdeco" is the bbox, "all" every kind; "viewpoint"
# and "material" are accepted too (rgl.clear resets the viewpoint; the
# material never persists here, so there is nothing to clear).
check_scene_types <- function(type, extra = character()) {
  choices <- c("shapes", "lights", "bbox", "bboxdeco", "all", extra)
  shown <- paste0('"', setdiff(choices, "bboxdeco"), '"', collapse = ", ")
  if (!is.character(type) || length(type) == 0L || anyNA(type)) {
    stop_arg("type", sprintf("must name %s", shown))
  }
  hit <- pmatch(type, choices, duplicates.ok = TRUE)
  # "bbox" is a prefix of "bboxdeco": an exact match wins.
  hit[type == "bbox"] <- 3L
  if (anyNA(hit)) {
    stop_arg("type", sprintf('must be one of %s, not "%s"', shown, type[is.na(hit)][1]))
  }
  out <- choices[hit]
  out[out == "bboxdeco"] <- "bbox"
  if ("all" %in% out) out <- c(setdiff(out, "all"), "shapes", "lights", "bbox")
  unique(out)
}

# Runs `code`, which adds several objects to the current device, all or
# nothing: if it fails part way, the objects it had added are removed again
# and the error goes on, so the failed call leaves the scene as it was. (What
# can be checked first is; some errors only show in a later part.)
all_or_nothing <- function(code) {
  before <- vtk_call(rglvtk_subscene_ids, 0L)$id
  tryCatch(code, error = function(e) {
    added <- setdiff(vtk_call(rglvtk_subscene_ids, 0L)$id, before)
    for (id in rev(added)) try(vtk_call(rglvtk_pop_id, id), silent = TRUE)
    stop(e)
  })
}
