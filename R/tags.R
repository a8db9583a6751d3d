#' Find objects by their tags
#'
#' rgl 1.x's tags: every object drawn with a material carries the
#' material's `tag`, a single string (`""` by default), given as an argument
#' (`points3d(x, y, z, tag = "data")`, `plot3d(..., tag = "plot")`) or set
#' for what follows with [material3d()]`(tag = )`. `tagged3d()` translates
#' tags to object ids, or ids to tags; [ids3d()]`(tags = TRUE)` lists them,
#' [pop3d()]`(tag = )` removes objects by tag, and the exporters
#' ([writeOBJ()], [writePLY()], [writeSTL()]) and [addToSubscene3d()] take
#' `tags` in place of `ids`.
#'
#' @param tags Tags to look for (objects with any of them are found).
#' @param ids Instead of `tags`: ids whose tags are wanted, in this order.
#' @param full `TRUE` returns the rows of [ids3d()]`("all", tags = TRUE)`
#'   (`id`, `type`, `tag`) instead of a vector.
#' @param subscene The subscene to look in; `0` (the default) is the whole
#'   scene, `NA` the current subscene.
#' @return With `tags`: the ids of the objects carrying them, in the order
#'   the scene holds them. With `ids`: their tags (`NA` for an id not in the
#'   scene). With `full = TRUE`: a data frame.
#' @seealso [ids3d()], [pop3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' x <- rnorm(20); y <- rnorm(20); z <- rnorm(20)
#' plot3d(x, y, z, type = "s", col = "red", tag = "plot")
#' lines3d(x, y, z, tag = "path")
#' tagged3d("path")
#' tagged3d(ids = tagged3d("path"))
#' tagged3d("plot", full = TRUE)
#' pop3d(tag = "path")
#' ids3d(tags = TRUE)
#' close3d()
#' @export
tagged3d <- function(tags = NULL, ids = NULL, full = FALSE, subscene = 0) {
  if (missing(tags) + missing(ids) != 1L) {
    stop_arg(if (missing(tags)) "ids" else "tags",
             "must be given, and only one of 'tags' and 'ids'")
  }
  check_flag(full, "full")
  if (!is.null(tags) && (!is.atomic(tags) || anyNA(tags))) {
    stop_arg("tags", "must be tags (strings)")
  }
  if (!is.null(ids)) {
    if (!is.numeric(ids) || anyNA(ids) || any(ids != round(ids))) {
      stop_arg("ids", "must be object ids (whole numbers)")
    }
  }
  all <- ids3d("all", subscene = subscene, tags = TRUE)
  all <- if (!missing(tags)) all[all$tag %in% as.character(tags), , drop = FALSE] else
    all[match(ids, all$id), , drop = FALSE]
  if (full) return(all)
  if (!missing(tags) && !is.null(tags)) return(all$id)
  if (!missing(ids) && !is.null(ids)) return(all$tag)
  NULL
}
