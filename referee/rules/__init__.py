"""One module per rule. A rule looks at the state and a snapshot and proposes actions."""
