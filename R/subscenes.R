#' Subscenes: several views in one window
#'
#' A device's scene is a tree of subscenes, as in rgl 1.x. The root fills
#' the window; each subscene has a viewport, its own viewpoint, lights,
#' shapes, and optionally a background and a bounding box. The `rgl.*`
#' functions act on the *current* subscene (the root until another is
#' chosen). `newSubscene3d()` (also spelled `subscene3d()`) makes a child of
#' `parent` and makes it current; `useSubscene3d()` chooses one;
#' `currentSubscene3d()` tells which is current; `addToSubscene3d()` and
#' `delFromSubscene3d()` show or hide existing objects (lights, shapes,
#' bounding boxes, backgrounds) in a subscene without deleting them, and
#' `gc3d()` deletes the objects that no subscene shows.
#'
#' Each of the four *embeddings* says what a subscene takes from its parent:
#' `"inherit"` uses the parent's, `"replace"` its own, and `"modify"`
#' combines them. For `viewport`, `"replace"` measures the viewport against
#' the window and the others against the parent's viewport (`"inherit"`
#' covers it exactly). For `projection` (field of view and zoom) and
#' `model` (the orbit, user matrix and scale), `"inherit"` shares the
#' parent's: mouse navigation in the child then moves the parent's view.
#' `"modify"` of `model` applies the child's own user matrix after the
#' parent's; `"modify"` of `projection` is taken as `"replace"`. The mouse
#' always drives the subscene under the pointer (a drag that starts there).
#'
#' A subscene without a background of its own is drawn over its parent's
#' picture (neither colour nor depth is cleared, as in rgl); one with a
#' background clears its viewport to it. A new subscene starts with a copy
#' of its parent's viewpoint.
#'
#' @param viewport,projection,model,mouseMode How the new subscene is
#'   embedded: `"inherit"`, `"modify"` or `"replace"` (partial matching);
#'   `mouseMode` cannot be `"modify"`.
#' @param parent The parent subscene's id; by default the current subscene.
#' @param copyLights,copyShapes,copyBBoxDeco,copyBackground Whether the
#'   parent's lights, shapes, bounding box and background are shown in the
#'   new subscene too (the same objects, not copies).
#' @param newviewport The new subscene's viewport in pixels, `c(x, y, width,
#'   height)` from the window's bottom-left corner; when missing, a
#'   `"replace"` viewport covers the whole window.
#' @param ignoreExtent Whether the parent leaves this subscene's shapes out
#'   of the bounds it frames; by default `TRUE` unless `model = "inherit"`.
#' @return `newSubscene3d()`, `useSubscene3d()` and `currentSubscene3d()`:
#'   a subscene id (the first two invisibly); `addToSubscene3d()` and
#'   `delFromSubscene3d()`: the subscene's id, invisibly; `gc3d()`: the
#'   number of objects deleted, invisibly.
#' @seealso [mfrow3d()], [subsceneInfo()], [ids3d()], [pop3d()]
#' @examples
#' rgl.open(width = 256, height = 128, offscreen = TRUE)
#' rgl.bg(color = "white")
#' left <- newSubscene3d(newviewport = c(0, 0, 128, 128))
#' rgl.spheres(0, 0, 0, radius = 1, color = "red")
#' useSubscene3d(rootSubscene())
#' right <- newSubscene3d(newviewport = c(128, 0, 128, 128), copyBackground = FALSE)
#' rgl.bg(color = "grey80")           # a background of its own
#' rgl.quads(c(0, 1, 1, 0), c(0, 0, 1, 1), rep(0, 4), color = "blue")
#' currentSubscene3d() == right
#' subsceneInfo("root")$children
#' rgl.close()
#' @export
newSubscene3d <- function(viewport = "replace", projection = "replace", model = "replace",
                          mouseMode = "inherit", parent = currentSubscene3d(),
                          copyLights = TRUE, copyShapes = FALSE, copyBBoxDeco = copyShapes,
                          copyBackground = FALSE, newviewport, ignoreExtent) {
  embeddings <- c(
    viewport = check_embedding(viewport, "viewport"),
    projection = check_embedding(projection, "projection"),
    model = check_embedding(model, "model"),
    mouse = check_embedding(mouseMode, "mouseMode")
  )
  if (embeddings[["mouse"]] == "modify") stop_arg("mouseMode", "cannot be \"modify\"")
  for (flag in c("copyLights", "copyShapes", "copyBBoxDeco", "copyBackground")) {
    check_flag(get(flag), flag)
  }
  if (missing(ignoreExtent)) ignoreExtent <- embeddings[["model"]] != "inherit"
  check_flag(ignoreExtent, "ignoreExtent")
  if (!missing(newviewport)) newviewport <- check_pixel_viewport(newviewport, "newviewport")
  parent <- if (missing(parent)) current_or_open() else existing_subscene(parent, "parent")
  id <- vtk_call(rglvtk_subscene_new, parent, unname(embeddings), ignoreExtent)
  done <- FALSE
  on.exit(if (!done) vtk_call(rglvtk_pop_id, id), add = TRUE)
  # What the new subscene shows of its parent's: the same objects.
  copies <- c(lights = copyLights, shapes = copyShapes, bboxdeco = copyBBoxDeco,
              background = copyBackground)
  if (any(copies)) {
    held <- vtk_call(rglvtk_subscene_ids, parent, FALSE)
    shared <- held$id[subscene_id_kind(held$type) %in% names(copies)[copies]]
    if (length(shared)) vtk_call(rglvtk_subscene_add, id, as.integer(shared))
  }
  if (!missing(newviewport) && embeddings[["viewport"]] != "inherit") {
    vtk_call(rglvtk_subscene_set_viewport, id, newviewport)
  }
  vtk_call(rglvtk_subscene_use, id)
  done <- TRUE
  invisible(id)
}

#' @rdname newSubscene3d
#' @export
subscene3d <- newSubscene3d

#' @rdname newSubscene3d
#' @param dev The device to ask; by default the current one.
#' @export
currentSubscene3d <- function(dev = rgl.cur()) {
  with_device(dev, function() vtk_call(rglvtk_subscene_current, FALSE))
}

#' @rdname newSubscene3d
#' @export
rootSubscene <- function() {
  ensure_device()
  vtk_call(rglvtk_subscene_current, TRUE)
}

#' @rdname newSubscene3d
#' @param subscene A subscene id.
#' @export
useSubscene3d <- function(subscene) {
  subscene <- existing_subscene(subscene, "subscene")
  vtk_call(rglvtk_subscene_use, subscene)
  invisible(subscene)
}

#' @rdname newSubscene3d
#' @param ids Object ids (from [ids3d()]).
#' @param tags Instead of `ids`: the objects with these tags (see
#'   [tagged3d()]), from the whole scene.
#' @export
addToSubscene3d <- function(ids, tags, subscene = currentSubscene3d()) {
  ids <- check_object_ids(ids, tags)
  subscene <- if (missing(subscene)) current_or_open() else existing_subscene(subscene, "subscene")
  there <- vtk_call(rglvtk_subscene_ids, subscene)$id
  dups <- intersect(ids, there)
  if (length(dups)) {
    stop_arg("ids", sprintf("%s already in subscene %d", paste(dups, collapse = ", "), subscene))
  }
  tryCatch(vtk_call(rglvtk_subscene_add, subscene, ids),
           error = function(e) stop_arg("ids", paste("cannot be added:", conditionMessage(e))))
  invisible(subscene)
}

#' @rdname newSubscene3d
#' @export
delFromSubscene3d <- function(ids, tags, subscene = currentSubscene3d()) {
  ids <- check_object_ids(ids, tags)
  subscene <- if (missing(subscene)) current_or_open() else existing_subscene(subscene, "subscene")
  missing_ids <- vtk_call(rglvtk_subscene_delete, subscene, ids)
  if (length(missing_ids)) {
    warning(sprintf("subscene %d does not hold %s", subscene,
                    paste(missing_ids, collapse = ", ")), call. = FALSE)
  }
  invisible(subscene)
}

#' @rdname newSubscene3d
#' @param protect Ids that `gc3d()` keeps even when no subscene shows them.
#' @export
gc3d <- function(protect = NULL) {
  protect <- if (is.null(protect)) integer() else check_object_ids(protect)
  ensure_device()
  invisible(vtk_call(rglvtk_gc, protect))
}

#' Describe a subscene
#'
#' @param id A subscene id; `NA` is the current subscene, `"root"` the root.
#' @param embeddings Optionally, four new embeddings (`"inherit"`,
#'   `"modify"`, `"replace"`) for viewport, projection, model and mouse.
#' @param recursive Whether to describe the children too, in full.
#' @return A list with `id`, `parent` (`NULL` for the root), `children`
#'   (ids, or with `recursive = TRUE` their descriptions; absent without
#'   children), `embeddings` (named), `viewport` (fractions, as stored) and
#'   `pixels` (the viewport in the window's pixels, `x, y, width, height`).
#' @examples
#' rgl.open(width = 128, height = 64, offscreen = TRUE)
#' ids <- mfrow3d(1, 2)
#' subsceneInfo(ids[2])$pixels
#' str(subsceneInfo("root", recursive = TRUE)$children[[1]]$embeddings)
#' rgl.close()
#' @export
subsceneInfo <- function(id = NA, embeddings, recursive = FALSE) {
  check_flag(recursive, "recursive")
  id <- if (identical(id, "root")) {
    rootSubscene()
  } else if (is_na_scalar(id)) {
    current_or_open()
  } else {
    existing_subscene(id, "id")
  }
  if (!missing(embeddings)) {
    if (!is.character(embeddings) || length(embeddings) != 4L) {
      stop_arg("embeddings", "must be 4 names for viewport, projection, model and mouse")
    }
    embeddings <- vapply(embeddings, check_embedding, character(1), name = "embeddings",
                         USE.NAMES = FALSE)
    if (embeddings[4] == "modify") {
      stop_arg("embeddings", "cannot make the mouse embedding \"modify\"")
    }
    vtk_call(rglvtk_subscene_set_embeddings, id, embeddings)
  }
  info <- vtk_call(rglvtk_subscene_info, id)
  out <- list(id = info$id, parent = if (info$parent == 0L) NULL else info$parent)
  if (length(info$children)) {
    out$children <- if (recursive) {
      lapply(info$children, subsceneInfo, recursive = TRUE)
    } else {
      info$children
    }
  }
  out$embeddings <- stats::setNames(info$embeddings, c("viewport", "projection", "model", "mouse"))
  out$viewport <- stats::setNames(info$viewport, c("x", "y", "width", "height"))
  out$pixels <- stats::setNames(info$pixels, c("x", "y", "width", "height"))
  out
}

#' Ids of the objects in a subscene, and removing objects by id
#'
#' `ids3d()` lists objects with their types; `pop3d()` removes the most
#' recent object of a type from the current subscene, or any objects by id
#' from the whole scene (a subscene is removed with its descendants).
#'
#' @param type Which objects: any of `"shapes"`, `"lights"`, `"bboxdeco"`,
#'   `"background"`, `"subscene"`, or `"all"`.
#' @param subscene The subscene: `NA` is the current one, `0` the whole scene.
#' @param tags Whether to add a column `tag`: the material tag of each
#'   shape and bbox decoration (`""` for none; lights, backgrounds and
#'   subscenes have none), see [tagged3d()].
#' @return `ids3d()`: a data frame with `id` and `type` (a shape's kind,
#'   `"light"`, `"bboxdeco"`, `"background"` or `"subscene"`), and `tag`
#'   when asked for. `pop3d()`: `NULL`, invisibly.
#' @examples
#' rgl.open(width = 64, height = 64, offscreen = TRUE)
#' rgl.points(1:3, 1:3, 1:3)
#' id <- rgl.spheres(0, 0, 0, 1)
#' ids3d()
#' pop3d(id = id)
#' ids3d("all")
#' rgl.close()
#' @export
ids3d <- function(type = "shapes", subscene = NA, tags = FALSE) {
  kinds <- check_id_types(type)
  check_flag(tags, "tags")
  sub <- if (is_na_scalar(subscene)) {
    current_or_open()
  } else if (identical(check_subscene_id(subscene, "subscene", zero_ok = TRUE), 0L)) {
    ensure_device()
    0L
  } else {
    existing_subscene(subscene, "subscene")
  }
  held <- vtk_call(rglvtk_subscene_ids, sub)
  # The whole scene lists each object once, though several subscenes show it (as rgl).
  keep <- subscene_id_kind(held$type) %in% kinds & !duplicated(held$id)
  out <- data.frame(id = held$id[keep], type = held$type[keep], stringsAsFactors = FALSE)
  # As rgl: only objects with a material carry a tag (its background's is not read).
  if (tags) out$tag <- ifelse(out$type == "background", "", held$tag[keep])
  out
}

#' @rdname ids3d
#' @param id Ids of objects to remove; `0` removes the most recent object of
#'   `type` in the current subscene (for `"subscene"`: the current subscene).
#' @param tag Instead of `id`: remove the shapes and bbox decorations (of
#'   `type`) with these tags, anywhere in the scene.
#' @export
pop3d <- function(type = "shapes", id = 0, tag = NULL) {
  if (!is.null(tag)) {
    if (!missing(id)) stop_arg("tag", "cannot be given with 'id': give one of them")
    if (!is.character(tag) || anyNA(tag)) stop_arg("tag", "must be tags (strings)")
    kinds <- check_id_types(type)
    ensure_device()
    all <- ids3d("all", subscene = 0, tags = TRUE)
    taggable <- intersect(kinds, c("shapes", "bboxdeco"))
    hit <- all$tag %in% tag & subscene_id_kind(all$type) %in% taggable
    id <- unique(all$id[hit])
    if (!length(id)) return(invisible(NULL))
    return(rgl.pop(id = id))
  }
  if (length(id) && all(id == 0) && identical(type, "subscene")) {
    ensure_device()
    current <- currentSubscene3d()
    if (current == rootSubscene()) stop_arg("type", "\"subscene\": the root cannot be removed")
    return(rgl.pop(id = current))
  }
  rgl.pop(type = type, id = id)
}

#' Several subscenes in a grid
#'
#' `mfrow3d(nr, nc)` divides the current subscene (or `parent`) into an
#' `nr` by `nc` grid of new subscenes, like [graphics::par()]'s `mfrow`;
#' `layout3d()` divides it as [graphics::layout()] does. Each cell is made
#' with [newSubscene3d()] (so it has its own viewpoint, and the parent's
#' lights), the first becomes current, and `next3d()` moves through them.
#' The cells are remembered per device by `subsceneList()`; a new layout
#' made without `parent` from inside the previous one replaces it (as
#' `clearSubsceneList()` would). A layout has at most 1024 cells (each is
#' a renderer of its own), and is made whole or not at all.
#'
#' @param nr,nc Rows and columns.
#' @param byrow Whether cells are numbered by rows (as `mfrow`) or columns.
#' @param mat,widths,heights A layout matrix of cell numbers `1..n`, and the
#'   relative widths of its columns and heights of its rows.
#' @param parent The subscene to divide; `NA` is the current one.
#' @param sharedMouse Whether dragging the mouse in one cell moves all of
#'   them (each lists the others as listeners).
#' @param ... Passed to [newSubscene3d()] for every cell.
#' @return `mfrow3d()` and `layout3d()`: the cells' subscene ids, invisibly.
#'   `next3d()`: the id of the new current subscene, invisibly.
#'   `subsceneList()`: the current list, or `NULL`. `clearSubsceneList()`:
#'   the current subscene, invisibly.
#' @examples
#' rgl.open(width = 256, height = 128, offscreen = TRUE)
#' mfrow3d(1, 2)
#' rgl.bg(color = "lightblue")
#' rgl.spheres(0, 0, 0, 1, color = "red")
#' next3d()
#' rgl.bg(color = "lightyellow")
#' rgl.viewpoint(theta = 45, phi = 30)
#' rgl.quads(c(0, 1, 1, 0), c(0, 0, 1, 1), rep(0, 4), color = "blue")
#' f <- tempfile(fileext = ".png")
#' rgl.snapshot(f)
#' rgl.close()
#' @export
mfrow3d <- function(nr, nc, byrow = TRUE, parent = NA, sharedMouse = FALSE, ...) {
  nr <- check_count(nr, "nr")
  nc <- check_count(nc, "nc")
  check_flag(byrow, "byrow")
  if (as.double(nr) * nc > max_layout_cells) {
    stop_arg("nr", sprintf("* nc is %.0f cells; a layout has at most %d", as.double(nr) * nc,
                           max_layout_cells))
  }
  cells <- matrix(seq_len(nr * nc), nr, nc, byrow = byrow)
  layout_cells(cells, rep(1, nc), rep(1, nr), parent, missing(parent), sharedMouse, ...)
}

#' @rdname mfrow3d
#' @export
layout3d <- function(mat, widths = rep.int(1, ncol(mat)), heights = rep.int(1, nrow(mat)),
                     parent = NA, sharedMouse = FALSE, ...) {
  if (!is.numeric(mat) || length(mat) == 0L || anyNA(mat) || any(mat != round(mat))) {
    stop_arg("mat", "must be a matrix of whole numbers 1..n")
  }
  mat <- as.matrix(mat)
  n <- max(mat)
  # Before seq_len(n): layout3d(matrix(2e9)) would ask for gigabytes.
  if (n > max_layout_cells) {
    stop_arg("mat", sprintf("asks for %.0f cells; a layout has at most %d", n, max_layout_cells))
  }
  if (n < 1 || !all(seq_len(n) %in% mat)) {
    stop_arg("mat", sprintf("must hold every number from 1 to %d", max(n, 1)))
  }
  check_weights <- function(w, name, size) {
    if (!is.numeric(w) || length(w) != size || anyNA(w) || any(!is.finite(w)) || any(w <= 0)) {
      stop_arg(name, sprintf("must be %d positive numbers", size))
    }
    w
  }
  widths <- check_weights(widths, "widths", ncol(mat))
  heights <- check_weights(heights, "heights", nrow(mat))
  layout_cells(mat, widths, heights, parent, missing(parent), sharedMouse, ...)
}

#' @rdname mfrow3d
#' @param current The subscene to move on from; `NA` is the current one.
#' @param clear Whether to clear the shapes and bounding box of the
#'   subscene moved to.
#' @param reuse Whether to stay in the current subscene while it is empty.
#' @export
next3d <- function(current = NA, clear = TRUE, reuse = TRUE) {
  check_flag(clear, "clear")
  check_flag(reuse, "reuse")
  current <- if (is_na_scalar(current)) {
    current_or_open()
  } else {
    existing_subscene(current, "current")
  }
  cells <- subsceneList()
  while (!is.null(cells) && !current %in% cells) cells <- attr(cells, "prev")
  if (is.null(cells)) cells <- current
  alive <- all_subscenes()
  cells_alive <- cells[cells %in% alive]
  if (!length(cells_alive)) stop("'subsceneList()' holds no subscene of this device", call. = FALSE)
  at <- match(current, cells_alive)
  if (is.na(at)) at <- 0L
  empty <- at > 0L && !vtk_call(rglvtk_subscene_info, current)$has.objects
  if (!(reuse && empty)) at <- if (at >= length(cells_alive)) 1L else at + 1L
  target <- cells_alive[at]
  vtk_call(rglvtk_subscene_use, target)
  if (clear) {
    vtk_call(rglvtk_subscene_clear, target, "shapes")
    vtk_call(rglvtk_subscene_clear, target, "bbox")
  }
  invisible(target)
}

#' @rdname mfrow3d
#' @param value A new subscene list for `window`.
#' @param window A device id.
#' @export
subsceneList <- function(value, window = rgl.cur()) {
  lists <- subscene_lists$by_device
  lists <- lists[names(lists) %in% as.character(rglvtk_device_ids())]
  if (!missing(value)) lists[[as.character(window)]] <- value
  subscene_lists$by_device <- lists
  lists[[as.character(window)]]
}

#' @rdname mfrow3d
#' @param delete Whether to remove the subscenes of the current list.
#' @export
clearSubsceneList <- function(delete = currentSubscene3d() %in% subsceneList(),
                              window = rgl.cur()) {
  if (!missing(window)) rgl.set(window, silent = TRUE)
  cells <- subsceneList()
  if (isTRUE(delete) && length(cells)) {
    alive <- cells[cells %in% all_subscenes()]
    parent <- if (length(alive)) subsceneInfo(alive[1])$parent else NULL
    for (cell in alive) vtk_call(rglvtk_pop_id, cell)
    vtk_call(rglvtk_subscene_use, if (is.null(parent)) rootSubscene() else parent)
  }
  subsceneList(attr(cells, "prev"))
  invisible(currentSubscene3d())
}

# --- helpers -----------------------------------------------------------------

subscene_lists <- new.env(parent = emptyenv())

# The cells of a layout matrix as subscenes of `parent`, in pixels of its
# viewport; rows count from the top, as in graphics::layout(). All or
# nothing: a cell that cannot be made takes the others back with it, and
# the previous layout goes only once the new one stands.
layout_cells <- function(mat, widths, heights, parent, default_parent, sharedMouse, ...) {
  check_flag(sharedMouse, "sharedMouse")
  choose_parent <- is_na_scalar(parent)
  if (!choose_parent) parent <- existing_subscene(parent, "parent")
  ensure_device()
  old <- subsceneList()
  alive <- all_subscenes()
  current <- currentSubscene3d()
  # rgl: a new layout made from inside the last one replaces it.
  replacing <- default_parent && current %in% old
  if (choose_parent) {
    parent <- if (replacing) {
      first <- old[old %in% alive][1]
      subsceneInfo(first)$parent %||% rootSubscene()
    } else {
      current
    }
  }
  box <- subsceneInfo(parent)$pixels
  w <- box[["width"]] * widths / sum(widths)
  h <- box[["height"]] * heights / sum(heights)
  left <- box[["x"]] + c(0, cumsum(w))
  # The top row is at the top of the viewport.
  top <- box[["y"]] + box[["height"]] - c(0, cumsum(h))
  cells <- integer()
  done <- FALSE
  on.exit(if (!done) {
    for (cell in rev(cells)) vtk_call(rglvtk_pop_id, cell)
    vtk_call(rglvtk_subscene_use, current)
  }, add = TRUE)
  for (i in seq_len(max(mat))) {
    rows <- range(row(mat)[mat == i])
    cols <- range(col(mat)[mat == i])
    vp <- c(left[cols[1]], top[rows[2] + 1], sum(w[cols[1]:cols[2]]), sum(h[rows[1]:rows[2]]))
    cells <- c(cells, newSubscene3d(newviewport = vp, parent = parent, ...))
  }
  if (sharedMouse) {
    for (cell in cells) vtk_call(rglvtk_subscene_set_listeners, cell, cells)
  }
  done <- TRUE
  if (replacing) {
    for (cell in old[old %in% alive & !old %in% cells]) vtk_call(rglvtk_pop_id, cell)
  }
  vtk_call(rglvtk_subscene_use, cells[1])
  attr(cells, "prev") <- if (default_parent) attr(old, "prev") else old
  subsceneList(cells)
  invisible(cells)
}

# Each cell is a renderer: a bound keeps a typo (mfrow3d(1e6, 1)) from
# taking minutes.
max_layout_cells <- 1024L

`%||%` <- function(a, b) if (is.null(a)) b else a

all_subscenes <- function() {
  held <- vtk_call(rglvtk_subscene_ids, 0L)
  c(vtk_call(rglvtk_subscene_current, TRUE), held$id[held$type == "subscene"])
}

# ids3d()'s type names for the type column of rglvtk_subscene_ids.
subscene_id_kind <- function(type) {
  out <- rep("shapes", length(type))
  out[type == "light"] <- "lights"
  out[type == "bboxdeco"] <- "bboxdeco"
  out[type == "background"] <- "background"
  out[type == "subscene"] <- "subscene"
  out
}

check_id_types <- function(type) {
  choices <- c("shapes", "lights", "bboxdeco", "background", "subscene", "all")
  if (!is.character(type) || length(type) == 0L || anyNA(type)) {
    stop_arg("type", sprintf("must name %s", paste0('"', choices, '"', collapse = ", ")))
  }
  hit <- pmatch(type, c(choices, "bbox"), duplicates.ok = TRUE)
  if (anyNA(hit)) {
    stop_arg("type", sprintf("must name %s, not \"%s\"",
                             paste0('"', choices, '"', collapse = ", "), type[is.na(hit)][1]))
  }
  out <- c(choices, "bboxdeco")[hit]
  if ("all" %in% out) out <- choices[-length(choices)]
  unique(out)
}

# NA, the "current one" of the subscene arguments.
is_na_scalar <- function(x) length(x) == 1L && is.atomic(x) && is.na(x)

# A subscene id the current device has; never opens a device (with none
# open, no id names a subscene).
existing_subscene <- function(x, name) {
  id <- check_subscene_id(x, name)
  if (rgl.cur() == 0L) stop_arg(name, sprintf("%d is not a subscene: no device is open", id))
  if (!vtk_call(rglvtk_subscene_exists, id)) {
    stop_arg(name, sprintf("%d is not a subscene of device %d", id, rgl.cur()))
  }
  id
}

current_or_open <- function() {
  ensure_device()
  vtk_call(rglvtk_subscene_current, FALSE)
}

check_embedding <- function(x, name) check_choice(x, name, c("inherit", "modify", "replace"))

check_subscene_id <- function(x, name, zero_ok = FALSE) {
  if (!is.numeric(x) || length(x) != 1L || is.na(x) || x != round(x) ||
      x < (if (zero_ok) 0 else 1) || x > .Machine$integer.max) {
    stop_arg(name, "must be one subscene id (a whole number >= 1)")
  }
  as.integer(x)
}

check_object_ids <- function(ids, tags) {
  if (!missing(tags)) {
    if (!missing(ids)) stop_arg("tags", "cannot be given with 'ids': give one of them")
    if (!is.character(tags) || anyNA(tags)) stop_arg("tags", "must be tags (strings)")
    return(as.integer(tagged3d(tags)))
  }
  if (!is.numeric(ids) || anyNA(ids) || any(ids != round(ids)) || any(ids < 1) ||
      any(ids > .Machine$integer.max)) {
    stop_arg("ids", "must be object ids (whole numbers >= 1)")
  }
  as.integer(ids)
}

check_pixel_viewport <- function(x, name) {
  if (!is.numeric(x) || length(x) != 4L || anyNA(x) || any(!is.finite(x)) || any(x[3:4] <= 0)) {
    stop_arg(name, "must be c(x, y, width, height) in pixels, with width and height > 0")
  }
  as.numeric(x)
}

# Runs `f` with device `dev` current, then makes the previous one current.
with_device <- function(dev, f) {
  ensure_device()
  dev <- check_count(dev, "dev")
  previous <- rgl.cur()
  if (dev != previous) {
    rgl.set(dev, silent = TRUE)
    on.exit(rgl.set(previous, silent = TRUE), add = TRUE)
  }
  f()
}
