# clients: nothing to build yet (see README.md in this folder).
