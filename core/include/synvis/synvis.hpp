// synvis's public API in one include: sessions, worlds and frames, scenes, results, the log and the version.
#pragma once

#include <synvis/algorithm.hpp>
#include <synvis/default_scene.hpp>
#include <synvis/detection.hpp>
#include <synvis/frame.hpp>
#include <synvis/log.hpp>
#include <synvis/observer.hpp>
#include <synvis/pass_image.hpp>
#include <synvis/pixel_rect.hpp>
#include <synvis/reduction.hpp>
#include <synvis/results.hpp>
#include <synvis/sampling.hpp>
#include <synvis/scene.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>
#include <synvis/status.hpp>
#include <synvis/version.hpp>
#include <synvis/world.hpp>
