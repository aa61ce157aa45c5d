# Training the two stages: data preparation, the optimiser, the VQ-VAE and generator loops.
gazecast_layer(train
  SOURCES src/training_data.cpp src/augment.cpp src/optimizer.cpp src/trainer.cpp src/goal_trainer.cpp
  DEPENDS gazecast_model)
