// Placeholder until the ImGui window loop lands: draws the solver in the window, no panel.
#include "app/session.h"
#include "gl/gl.h"

namespace sf::app {

int runWindow(Session& session) {
  GLFWwindow* w = session.context().glfwWindow();
  while (!glfwWindowShouldClose(w)) {
    glfwPollEvents();
    session.step();
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(w, &fw, &fh);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fw, fh);
    session.sim().draw();
    glfwSwapBuffers(w);
  }
  return 0;
}

}  // namespace sf::app
