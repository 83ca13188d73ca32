statistics: {}
