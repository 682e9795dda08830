# The one way tests are registered (after F3D's per-kind CMake helpers):
#
#   stepgraph_add_test(NAME <name> KIND gtest|qtest|render|command
#       [LABELS <label>...]          # CTest labels, for `ctest -L`
#       [TIMEOUT <seconds>]          # per CTest entry (defaults: gtest none, qtest 240, render 120)
#       [OPENS_WINDOW]               # maps windows on the X display: takes the window lock
#                                    # (implied by qtest, see below)
#       # gtest and qtest: a test program <name> built from
#       SOURCES <file>... [LIBS <target>...]
#       # qtest only:
#       [TEST_PREFIX <prefix>]       # CTest entries are <prefix><function>, default "<name>."
#       # render only (the entry is render.<name>):
#       SCENE <scene> [SIZE WxH]     # a built-in scene of stepgraph_render_check (SIZE: 900x520)
#       | COMMAND <program> <args>...  # any command; @OUTPUT@ stands for the candidate PNG
#       [THRESHOLD <t>]              # image error allowed (ImageCompare.h), default 1
#       [NEEDS_DATA]                 # reads ../shared/mocap (see "Real data" below)
#       # command only (the entry is <name>):
#       COMMAND <program> <args>...) # a script or program whose exit code is the verdict
#
# gtest: every test of the program is its own CTest entry (gtest_discover_tests, after the
#   build). Its properties are set by a CTest include file that runs after discovery, so
#   list-valued properties (several LABELS) survive, which gtest_discover_tests' PROPERTIES
#   would split.
# qtest: one CTest entry per test function, read from the `private slots:` sections of the
#   SOURCES when CMake configures (a changed source re-runs it; init/cleanup and *_data slots
#   are not tests). A listed function QTest does not know fails its entry. The program runs
#   on the X display (QT_QPA_PLATFORM=xcb); exit code 77 is a skip.
# render: renders offscreen to <build>/Testing/Temporary/<name>.png and compares it with
#   tests/baselines/<name>.png (vtkImageDifference, tests/gui/support/ImageCompare.h). A
#   missing baseline writes the candidate and fails with the command that accepts it; with
#   STEPGRAPH_ACCEPT_BASELINES=1 in the environment the candidate becomes the baseline. A failed
#   comparison writes <name>.diff.png next to the candidate. COMMAND tests run through
#   cmake/RunRenderTest.cmake. Labels "gui;render" are always added.
# command: one CTest entry running COMMAND (generator expressions allowed), e.g. the hostile
#   corpus (tests/hostile/run-hostile.sh). It passes on exit 0 and fails otherwise: no exit
#   code or output makes it a skip. STEPGRAPH_DATA and STEPGRAPH_SOURCE_DIR are set as for
#   render tests.
#
# The window lock: the X server of a test run (Xvfb, no window manager) gives the keyboard
# focus to the window mapped last, so a window shown by a parallel test steals key events and
# window shortcuts (Space plays) miss. Every test that maps a window (all qtest entries, render
# tests with OPENS_WINDOW) takes RESOURCE_LOCK ${STEPGRAPH_WINDOW_LOCK}; offscreen renders
# map none and run in parallel.
#
# Real data: where the shared takes are and where the source tree is are compiled into
# stepgraph_test_support (STEPGRAPH_DATA and STEPGRAPH_SOURCE_DIR override them). A program
# that finds no data skips (gtest: GTEST_SKIP, qtest and render: exit 77 or "STEPGRAPH_SKIP: "),
# and fails instead when STEPGRAPH_REQUIRE_DATA=1 (CI, .ci/run).
set(STEPGRAPH_WINDOW_LOCK x_window_focus)
set(STEPGRAPH_RENDER_TEST_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/RunRenderTest.cmake)

function(stepgraph_add_test)
  cmake_parse_arguments(ARG "OPENS_WINDOW;NEEDS_DATA"
                        "NAME;KIND;TIMEOUT;TEST_PREFIX;SCENE;SIZE;THRESHOLD"
                        "LABELS;SOURCES;LIBS;COMMAND" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR
            "stepgraph_add_test(${ARG_NAME}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_NAME)
    message(FATAL_ERROR "stepgraph_add_test: NAME is required")
  endif()
  if(ARG_KIND STREQUAL "gtest")
    _stepgraph_register_gtest()
  elseif(ARG_KIND STREQUAL "qtest")
    _stepgraph_register_qtest()
  elseif(ARG_KIND STREQUAL "render")
    _stepgraph_register_render_test()
  elseif(ARG_KIND STREQUAL "command")
    _stepgraph_register_command_test()
  else()
    message(FATAL_ERROR
            "stepgraph_add_test(${ARG_NAME}): KIND must be gtest, qtest, render or command")
  endif()
endfunction()

# The test program of a gtest or qtest entry. Macros from here on: they read the caller's ARG_*.
macro(_stepgraph_add_test_program)
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "stepgraph_add_test(${ARG_NAME} KIND ${ARG_KIND}): SOURCES are required")
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} stepgraph_test_support stepgraph_warnings)
  foreach(label IN LISTS ARG_LABELS)
    set_property(GLOBAL APPEND PROPERTY STEPGRAPH_TEST_LABELS ${label})
    set_property(GLOBAL APPEND PROPERTY STEPGRAPH_TEST_PROGRAMS_${label} ${ARG_NAME})
  endforeach()
endmacro()

# Properties shared by the entries of every kind but LABELS (a list: callers quote it).
macro(_stepgraph_common_properties out)
  set(${out} "")
  if(ARG_TIMEOUT)
    list(APPEND ${out} TIMEOUT ${ARG_TIMEOUT})
  endif()
  if(ARG_OPENS_WINDOW)
    list(APPEND ${out} RESOURCE_LOCK ${STEPGRAPH_WINDOW_LOCK})
  endif()
endmacro()

macro(_stepgraph_register_gtest)
  _stepgraph_add_test_program()
  target_link_libraries(${ARG_NAME} PRIVATE GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60 TEST_LIST ${ARG_NAME}_TESTS)
  # Runs after the discovery's own include file (TEST_INCLUDE_FILES keeps its order); the
  # labels are one bracket argument, so several stay one list.
  _stepgraph_common_properties(properties)
  string(JOIN " " properties ${properties})
  set(tests "\${${ARG_NAME}_TESTS}")
  string(CONCAT script
         "if(NOT \"${tests}\" STREQUAL \"\")\n"
         "  set_tests_properties(${tests} PROPERTIES\n"
         "    LABELS [==[${ARG_LABELS}]==] ${properties})\n"
         "endif()\n")
  set(properties_file ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}_properties.cmake)
  file(WRITE ${properties_file} "${script}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${properties_file})
endmacro()

# The test functions QTest would run: the `void name();` declarations of every
# `private slots:` section, minus QTest's fixtures and data functions.
function(_stepgraph_qtest_functions out)
  set(functions "")
  foreach(source ${ARGN})
    get_filename_component(source ${source} ABSOLUTE)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
    file(READ ${source} text)
    # ';' separates CMake list items and unbalanced brackets stop it doing so; comments may
    # mention declarations: drop them all.
    string(REPLACE ";" "<semicolon>" text "${text}")
    string(REPLACE "[" "<" text "${text}")
    string(REPLACE "]" ">" text "${text}")
    string(REGEX REPLACE "//[^\n]*" "" text "${text}")
    string(REGEX REPLACE "/\\*([^*]|\\*+[^*/])*\\*+/" "" text "${text}")
    # Each section ends at the next access specifier or at the end of the class.
    string(REGEX MATCHALL "private[ \t]+(slots|Q_SLOTS)[ \t]*:[^}]*" sections "${text}")
    foreach(section ${sections})
      string(REGEX REPLACE "^private[ \t]+(slots|Q_SLOTS)[ \t]*:" "" section "${section}")
      string(REGEX REPLACE
             "[ \t\r\n](public|protected|private|signals|Q_SIGNALS)[ \t]*(slots|Q_SLOTS)?[ \t]*:.*"
             "" section "${section}")
      string(REGEX MATCHALL "void[ \t\r\n]+[A-Za-z_][A-Za-z0-9_]*[ \t\r\n]*\\([ \t\r\n]*\\)"
                            declarations "${section}")
      foreach(declaration ${declarations})
        string(REGEX REPLACE "^void[ \t\r\n]+([A-Za-z0-9_]+).*" "\\1" fn "${declaration}")
        if(NOT fn MATCHES "^(initTestCase|cleanupTestCase|init|cleanup)$|_data$")
          list(APPEND functions ${fn})
        endif()
      endforeach()
    endforeach()
  endforeach()
  set(${out} ${functions} PARENT_SCOPE)
endfunction()

macro(_stepgraph_register_qtest)
  _stepgraph_add_test_program()
  set_target_properties(${ARG_NAME} PROPERTIES AUTOMOC ON)
  target_link_libraries(${ARG_NAME} PRIVATE Qt5::Test)
  if(NOT DEFINED ARG_TEST_PREFIX)
    set(ARG_TEST_PREFIX "${ARG_NAME}.")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 240)
  endif()
  set(ARG_OPENS_WINDOW ON)  # QWidget tests show their windows
  _stepgraph_qtest_functions(functions ${ARG_SOURCES})
  if(NOT functions)
    message(FATAL_ERROR "stepgraph_add_test(${ARG_NAME} KIND qtest): no test function in the "
                        "private slots of ${ARG_SOURCES}")
  endif()
  _stepgraph_common_properties(properties)
  foreach(fn ${functions})
    add_test(NAME ${ARG_TEST_PREFIX}${fn} COMMAND ${ARG_NAME} ${fn})
    set_tests_properties(${ARG_TEST_PREFIX}${fn} PROPERTIES LABELS "${ARG_LABELS}" ${properties}
      SKIP_RETURN_CODE 77
      ENVIRONMENT "STEPGRAPH_SOURCE_DIR=${CMAKE_SOURCE_DIR};QT_QPA_PLATFORM=xcb")
  endforeach()
endmacro()

macro(_stepgraph_register_render_test)
  if((ARG_SCENE AND ARG_COMMAND) OR (NOT ARG_SCENE AND NOT ARG_COMMAND))
    message(FATAL_ERROR "stepgraph_add_test(${ARG_NAME} KIND render): give SCENE or COMMAND")
  endif()
  if(NOT ARG_SIZE)
    set(ARG_SIZE 900x520)
  endif()
  if(NOT ARG_THRESHOLD)
    set(ARG_THRESHOLD 1)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  set(candidate ${CMAKE_BINARY_DIR}/Testing/Temporary/${ARG_NAME}.png)
  set(baseline ${CMAKE_SOURCE_DIR}/tests/baselines/${ARG_NAME}.png)
  if(ARG_SCENE)
    add_test(NAME render.${ARG_NAME}
             COMMAND stepgraph_render_check --scene ${ARG_SCENE} --out ${candidate}
                     --size ${ARG_SIZE} --baseline ${baseline} --threshold ${ARG_THRESHOLD})
  else()
    # Lists cannot cross -D intact; join the command with a separator no argument contains.
    string(REPLACE ";" "<|>" joined "${ARG_COMMAND}")
    set(data_check "")
    if(ARG_NEEDS_DATA)
      set(data_check "-DDATA_MANIFEST=${STEPGRAPH_DATA_DIR}/MANIFEST.tsv")
    endif()
    add_test(NAME render.${ARG_NAME}
             COMMAND ${CMAKE_COMMAND} "-DRENDER_COMMAND=${joined}" -DCANDIDATE=${candidate}
                     ${data_check}
                     -DBASELINE=${baseline} -DTHRESHOLD=${ARG_THRESHOLD}
                     -DCHECK=$<TARGET_FILE:stepgraph_render_check>
                     -P ${STEPGRAPH_RENDER_TEST_SCRIPT})
  endif()
  list(PREPEND ARG_LABELS gui render)
  _stepgraph_common_properties(properties)
  set_tests_properties(render.${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" ${properties}
    SKIP_RETURN_CODE 77
    SKIP_REGULAR_EXPRESSION "STEPGRAPH_SKIP: "
    ENVIRONMENT "STEPGRAPH_DATA=${STEPGRAPH_DATA_DIR};STEPGRAPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endmacro()

macro(_stepgraph_register_command_test)
  if(NOT ARG_COMMAND OR ARG_SOURCES OR ARG_SCENE)
    message(FATAL_ERROR "stepgraph_add_test(${ARG_NAME} KIND command): give COMMAND only")
  endif()
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_COMMAND})
  _stepgraph_common_properties(properties)
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" ${properties}
    ENVIRONMENT "STEPGRAPH_DATA=${STEPGRAPH_DATA_DIR};STEPGRAPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endmacro()

# One build target per label, tests-<label>, that builds the test programs of that label and
# what they link, and nothing else: `cmake --build B --target tests-io tests-analytics` builds
# the io and analytics suites without the CLI or the GUI (./dev sanitize). Call it once, after
# every test is added.
function(stepgraph_add_test_program_targets)
  get_property(labels GLOBAL PROPERTY STEPGRAPH_TEST_LABELS)
  list(REMOVE_DUPLICATES labels)
  foreach(label IN LISTS labels)
    get_property(programs GLOBAL PROPERTY STEPGRAPH_TEST_PROGRAMS_${label})
    add_custom_target(tests-${label})
    add_dependencies(tests-${label} ${programs})
  endforeach()
endfunction()
