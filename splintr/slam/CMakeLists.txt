# SPLINTR's topological SLAM (thesis ch. 5): engine, SQLite map store, Graphviz maps; the visual
# vocabulary and bag-of-words index (issue 15).
add_library(splintr_slam src/map.cpp src/engine.cpp src/store.cpp src/graphviz.cpp src/slam_config.cpp
            src/vocabulary.cpp src/bow_index.cpp src/candidate_index.cpp src/bow_similarity.cpp)
target_include_directories(splintr_slam PUBLIC include)
target_link_libraries(splintr_slam PUBLIC splintr_core PRIVATE SQLite::SQLite3 Boost::headers)
