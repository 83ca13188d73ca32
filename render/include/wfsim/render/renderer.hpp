#pragma once

namespace wfsim::render {

// Placeholder until the rendering issue lands.
bool osmesaAvailable();

}  // namespace wfsim::render
