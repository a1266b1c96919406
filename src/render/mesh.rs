//! CPU-side meshes (vertices plus indices) and their upload to GPU buffers.
//!
//! Generic over the vertex type; the shape builders for each kind of geometry live with
//! that geometry (court, net, trail, ball).

use bytemuck::Pod;
use glam::Vec3;
use wgpu::util::DeviceExt;

use super::gpu_types::LitVertex;

/// Triangles as indexed vertices.
#[derive(Clone, Debug)]
pub struct Mesh<V> {
    /// The vertices.
    pub vertices: Vec<V>,
    /// Triangle list indices into `vertices`.
    pub indices: Vec<u32>,
}

impl<V> Default for Mesh<V> {
    fn default() -> Self {
        Self {
            vertices: Vec::new(),
            indices: Vec::new(),
        }
    }
}

impl<V: Copy> Mesh<V> {
    /// Appends a quad of four vertices given in order around its edge (a, b, c, d).
    pub fn push_quad(&mut self, a: V, b: V, c: V, d: V) {
        let base = self.vertices.len() as u32;
        self.vertices.extend([a, b, c, d]);
        self.indices
            .extend([base, base + 1, base + 2, base, base + 2, base + 3]);
    }

    /// Appends another mesh.
    pub fn append(&mut self, other: &Mesh<V>) {
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.indices.extend(other.indices.iter().map(|i| i + base));
    }
}

impl Mesh<LitVertex> {
    /// A horizontal rectangle at height `z_m` facing up.
    pub fn push_ground_rect(
        &mut self,
        min_xy: [f32; 2],
        max_xy: [f32; 2],
        z_m: f32,
        colour: [f32; 4],
    ) {
        let v = |x: f32, y: f32| LitVertex {
            position_m: [x, y, z_m],
            normal: [0.0, 0.0, 1.0],
            colour,
        };
        self.push_quad(
            v(min_xy[0], min_xy[1]),
            v(max_xy[0], min_xy[1]),
            v(max_xy[0], max_xy[1]),
            v(min_xy[0], max_xy[1]),
        );
    }

    /// An axis-aligned box (five faces: the bottom, on the court, is never seen).
    pub fn push_box(&mut self, min_m: Vec3, max_m: Vec3, colour: [f32; 4]) {
        let faces: [(Vec3, [Vec3; 4]); 5] = [
            (
                Vec3::Z,
                [
                    Vec3::new(min_m.x, min_m.y, max_m.z),
                    Vec3::new(max_m.x, min_m.y, max_m.z),
                    Vec3::new(max_m.x, max_m.y, max_m.z),
                    Vec3::new(min_m.x, max_m.y, max_m.z),
                ],
            ),
            (
                Vec3::X,
                [
                    Vec3::new(max_m.x, min_m.y, min_m.z),
                    Vec3::new(max_m.x, max_m.y, min_m.z),
                    Vec3::new(max_m.x, max_m.y, max_m.z),
                    Vec3::new(max_m.x, min_m.y, max_m.z),
                ],
            ),
            (
                Vec3::NEG_X,
                [
                    Vec3::new(min_m.x, max_m.y, min_m.z),
                    Vec3::new(min_m.x, min_m.y, min_m.z),
                    Vec3::new(min_m.x, min_m.y, max_m.z),
                    Vec3::new(min_m.x, max_m.y, max_m.z),
                ],
            ),
            (
                Vec3::Y,
                [
                    Vec3::new(max_m.x, max_m.y, min_m.z),
                    Vec3::new(min_m.x, max_m.y, min_m.z),
                    Vec3::new(min_m.x, max_m.y, max_m.z),
                    Vec3::new(max_m.x, max_m.y, max_m.z),
                ],
            ),
            (
                Vec3::NEG_Y,
                [
                    Vec3::new(min_m.x, min_m.y, min_m.z),
                    Vec3::new(max_m.x, min_m.y, min_m.z),
                    Vec3::new(max_m.x, min_m.y, max_m.z),
                    Vec3::new(min_m.x, min_m.y, max_m.z),
                ],
            ),
        ];
        for (normal, corners) in faces {
            let v = |p: Vec3| LitVertex {
                position_m: p.to_array(),
                normal: normal.to_array(),
                colour,
            };
            self.push_quad(v(corners[0]), v(corners[1]), v(corners[2]), v(corners[3]));
        }
    }
}

/// A mesh in GPU buffers, ready to draw.
#[derive(Debug)]
pub struct GpuMesh {
    /// Vertex buffer.
    pub vertex_buffer: wgpu::Buffer,
    /// Index buffer (u32).
    pub index_buffer: wgpu::Buffer,
    /// Number of indices.
    pub index_count: u32,
}

impl GpuMesh {
    /// Uploads a mesh; `None` for an empty one (nothing to draw, and wgpu buffers cannot be
    /// empty and mapped at creation).
    pub fn upload<V: Pod>(device: &wgpu::Device, label: &str, mesh: &Mesh<V>) -> Option<Self> {
        if mesh.indices.is_empty() || mesh.vertices.is_empty() {
            return None;
        }
        let vertex_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytemuck::cast_slice(&mesh.vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let index_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytemuck::cast_slice(&mesh.indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        Some(Self {
            vertex_buffer,
            index_buffer,
            index_count: mesh.indices.len() as u32,
        })
    }

    /// Draws the whole mesh with the pipeline already set.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_vertex_buffer(0, self.vertex_buffer.slice(..));
        pass.set_index_buffer(self.index_buffer.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..self.index_count, 0, 0..1);
    }
}
