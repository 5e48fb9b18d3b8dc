"""Language: English text -> command blocks -> frames -> an RCL queue."""
