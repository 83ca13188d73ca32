!gents:1, 4}
