!gents:0, 4, É]}
