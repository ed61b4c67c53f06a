"""Protocol layer: skill manifests, generated contracts, three-stage validation, tool runtime, MCP server, audit."""
