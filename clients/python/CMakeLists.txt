# The Python client: percept_pb2.py generated from the schema at build time,
# next to a copy of percept_client.py, so build/clients/python runs as is.
set(PERCEPT_PROTO ${PROJECT_SOURCE_DIR}/proto/percept.proto)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/percept_pb2.py
  COMMAND protobuf::protoc --python_out=${CMAKE_CURRENT_BINARY_DIR} -I ${PROJECT_SOURCE_DIR}/proto ${PERCEPT_PROTO}
  DEPENDS ${PERCEPT_PROTO}
  COMMENT "Generating percept_pb2.py")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/percept_client.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/percept_client.py ${CMAKE_CURRENT_BINARY_DIR}/
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/percept_client.py)
add_custom_target(percept_client_py ALL
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/percept_pb2.py ${CMAKE_CURRENT_BINARY_DIR}/percept_client.py)
