name: stop
description: Halt the arm at once. Always accepted, also while another call runs.
kind: stop
handler: stop
parameters: {}
