# A failed flush (fsync) of one file of an output set among several (io::writeFileSet flushes
# them on threads of their own). Its own program: it replaces fsync for the whole executable
# (FlushFaults.cpp), passing every call through unless a test arms a failure.
stepgraph_add_test(NAME io_flush_fault_tests KIND gtest SOURCES FileSetFlushFaultTest.cpp
                   LIBS stepgraph_io stepgraph_analytics LABELS io)
