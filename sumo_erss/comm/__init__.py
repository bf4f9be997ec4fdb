"""V2V communication: typed messages and a bus with delay, loss and non-response."""
