#pragma once
// final.png of a run (CONTRACTS.md): the scene cut away, the explored map (occupied cells,
// coloured by height), the trajectory coloured by modality, the home station.

#include <filesystem>

#include "harness/episode.hpp"

namespace tabv::harness {

void write_final_picture(const EpisodeResult& result, const std::filesystem::path& png);

}  // namespace tabv::harness
