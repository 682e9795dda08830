# gui/views: VTK views that render without Qt (shared by the renderer, the studio and the tests).
# gui/render: stepgraph-render, the executable behind `stepgraph render`.
# gui/studio: the Qt application on top of them.
add_subdirectory(views)
add_subdirectory(render)
add_subdirectory(studio)
