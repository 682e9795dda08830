# gui/views: VTK views that render without Qt (shared by the CLI, the studio and the tests).
# gui/studio: the Qt application on top of them.
add_subdirectory(views)
add_subdirectory(studio)
