"""Contains all the data models used in inputs/outputs"""

from .airspace_dto import AirspaceDto
from .airspace_dto_geojson_type_0 import AirspaceDtoGeojsonType0
from .algorithm_info import AlgorithmInfo
from .algorithm_info_params_item import AlgorithmInfoParamsItem
from .camera import Camera
from .camera_report import CameraReport
from .collision import Collision
from .corridor_dto import CorridorDto
from .cost_dto import CostDto
from .cost_terms import CostTerms
from .coverage_dto import CoverageDto
from .coverage_dto_prescription_type_0 import CoverageDtoPrescriptionType0
from .coverage_report import CoverageReport
from .energy import Energy
from .examples_response_200 import ExamplesResponse200
from .field_error import FieldError
from .format_ import Format
from .geo_json_polygon import GeoJsonPolygon
from .geo_point import GeoPoint
from .geo_position import GeoPosition
from .geojson_response_200 import GeojsonResponse200
from .job_fields import JobFields
from .job_links import JobLinks
from .job_list_item import JobListItem
from .job_page import JobPage
from .job_status import JobStatus
from .job_view import JobView
from .kmz_end import KmzEnd
from .limits import Limits
from .limits_view import LimitsView
from .lon_lat import LonLat
from .mission_dto import MissionDto
from .orientation import Orientation
from .origin import Origin
from .pattern import Pattern
from .peak_dto import PeakDto
from .penalty_mode import PenaltyMode
from .pipeline_dto import PipelineDto
from .plan_request import PlanRequest
from .plan_result import PlanResult
from .plan_result_frame_type_0 import PlanResultFrameType0
from .plan_result_params import PlanResultParams
from .planner_dto import PlannerDto
from .planner_dto_params_type_0 import PlannerDtoParamsType0
from .problem import Problem
from .progress import Progress
from .progress_stage import ProgressStage
from .pump import Pump
from .qgc_plan_end import QgcPlanEnd
from .qgc_plan_firmware import QgcPlanFirmware
from .qgc_plan_response_200 import QgcPlanResponse200
from .rate_report import RateReport
from .replan_request import ReplanRequest
from .segment import Segment
from .segment_kind import SegmentKind
from .sortie import Sortie
from .sortie_report import SortieReport
from .sorties_zip_end import SortiesZipEnd
from .sorties_zip_firmware import SortiesZipFirmware
from .stage_point import StagePoint
from .stage_report import StageReport
from .stream_event import StreamEvent
from .terrain_dto_type_0 import TerrainDtoType0
from .terrain_dto_type_0_kind import TerrainDtoType0Kind
from .terrain_dto_type_1 import TerrainDtoType1
from .terrain_dto_type_1_kind import TerrainDtoType1Kind
from .terrain_dto_type_2 import TerrainDtoType2
from .terrain_dto_type_2_kind import TerrainDtoType2Kind
from .terrain_list import TerrainList
from .terrain_metadata import TerrainMetadata
from .terrain_metadata_frame import TerrainMetadataFrame
from .vehicle import Vehicle
from .vehicle_kind import VehicleKind
from .verification import Verification
from .waypoints_end import WaypointsEnd
from .wind_dto import WindDto
from .zone_dto import ZoneDto
from .zone_kind import ZoneKind
from .zone_violation import ZoneViolation

__all__ = (
    "AirspaceDto",
    "AirspaceDtoGeojsonType0",
    "AlgorithmInfo",
    "AlgorithmInfoParamsItem",
    "Camera",
    "CameraReport",
    "Collision",
    "CorridorDto",
    "CostDto",
    "CostTerms",
    "CoverageDto",
    "CoverageDtoPrescriptionType0",
    "CoverageReport",
    "Energy",
    "ExamplesResponse200",
    "FieldError",
    "Format",
    "GeoJsonPolygon",
    "GeoPoint",
    "GeoPosition",
    "GeojsonResponse200",
    "JobFields",
    "JobLinks",
    "JobListItem",
    "JobPage",
    "JobStatus",
    "JobView",
    "KmzEnd",
    "Limits",
    "LimitsView",
    "LonLat",
    "MissionDto",
    "Orientation",
    "Origin",
    "Pattern",
    "PeakDto",
    "PenaltyMode",
    "PipelineDto",
    "PlanRequest",
    "PlanResult",
    "PlanResultFrameType0",
    "PlanResultParams",
    "PlannerDto",
    "PlannerDtoParamsType0",
    "Problem",
    "Progress",
    "ProgressStage",
    "Pump",
    "QgcPlanEnd",
    "QgcPlanFirmware",
    "QgcPlanResponse200",
    "RateReport",
    "ReplanRequest",
    "Segment",
    "SegmentKind",
    "Sortie",
    "SortieReport",
    "SortiesZipEnd",
    "SortiesZipFirmware",
    "StagePoint",
    "StageReport",
    "StreamEvent",
    "TerrainDtoType0",
    "TerrainDtoType0Kind",
    "TerrainDtoType1",
    "TerrainDtoType1Kind",
    "TerrainDtoType2",
    "TerrainDtoType2Kind",
    "TerrainList",
    "TerrainMetadata",
    "TerrainMetadataFrame",
    "Vehicle",
    "VehicleKind",
    "Verification",
    "WaypointsEnd",
    "WindDto",
    "ZoneDto",
    "ZoneKind",
    "ZoneViolation",
)
