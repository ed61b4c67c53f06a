"""The FSM task engine: scripted finite-state machines of skills (trees/fsm/*.yaml), bound by fixed rules."""
